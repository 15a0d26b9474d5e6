#include "document/GraspDocument.h"

#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "geometry/OutlineHandles.h"
#include "io/ProjectFile.h"
#include "model/JointCoupling.h"
#include "model/JointCouplingSlice.h"

#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>
#include <stdexcept>
#include <string>

namespace prehensile::widgets {

GraspDocument::GraspDocument(QObject* parent) : QObject(parent), undoStack_(std::make_unique<QUndoStack>())
{
    connect(undoStack_.get(), &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

GraspDocument::~GraspDocument()
{
    // Commands refer to the document: delete them while it still exists.
    undoStack_->clear();
}

const Analysis& GraspDocument::analysis()
{
    recomputeNow();
    return analysis_;
}

void GraspDocument::recomputeNow()
{
    if (stale_) {
        recompute();
    }
}

void GraspDocument::recompute()
{
    recomputeScheduled_ = false;
    if (!stale_) {
        return;
    }
    analysis_ = prehensile::analyze(grasp_);
    stale_ = false;
    emit analysisChanged();
}

void GraspDocument::changed(bool structural)
{
    // Contacts whose kappa_o follows the outline take its curvature as part of the same edit
    // (and so of the same undo step). A file is shown as it was written.
    if (followOutline_) {
        deriveContactGeometry(grasp_);
    }
    // An actuated finger's forces are computed, never stored: a tool that rescaled or balanced
    // them leaves the placeholders the file would read back.
    holdActuatedPlaceholders(grasp_);
    stale_ = true;
    if (!recomputeScheduled_) {
        recomputeScheduled_ = true;
        QTimer::singleShot(0, this, &GraspDocument::recompute);
    }
    if (structural) {
        if (!isValidRef(selection_)) {
            selection_ = {};
            emit selectionChanged();
        }
        emit structureChanged();
    }
    emit graspChanged();
}

// ---- files -------------------------------------------------------------------------------

void GraspDocument::reset(const Grasp& grasp, const QString& filePath)
{
    undoStack_->clear();
    grasp_ = grasp;
    filePath_ = filePath;
    selection_ = {};
    emit selectionChanged();
    followOutline_ = false;
    changed(true);
    followOutline_ = true;
    undoStack_->setClean();
    emit fileChanged();
    emit modifiedChanged(false);
}

void GraspDocument::restoreRecovered(const Grasp& grasp, const QString& filePath)
{
    reset(grasp, filePath.isEmpty() ? QString() : QFileInfo(filePath).absoluteFilePath());
    undoStack_->resetClean(); // emits cleanChanged(false), hence modifiedChanged(true)
}

bool GraspDocument::load(const QString& filePath, QString* error, QStringList* notes)
{
    const LoadResult result = loadProjectFile(filePath.toStdString());
    if (!result.ok()) {
        if (error != nullptr) {
            *error = QString::fromStdString(result.error.message);
        }
        return false;
    }
    reset(*result.grasp, QFileInfo(filePath).absoluteFilePath());
    if (!result.notes.empty()) {
        // The loader changed values (kappa_o taken from the outline): the grasp is no longer the
        // file's text, so the document is modified and Save writes what is analysed.
        undoStack_->resetClean();
    }
    if (notes != nullptr) {
        notes->clear();
        for (const std::string& note : result.notes) {
            notes->append(QString::fromStdString(note));
        }
    }
    return true;
}

bool GraspDocument::save(const QString& filePath, QString* error)
{
    // Never write a file that would not open again, and never replace the file on disk unless
    // the new bytes are on the disk and read back: the file is the one thing that must not be
    // lost (saveProjectFile: temporary file, checked writes, fsync, verify, rename).
    if (const SafeWriteResult written = saveProjectFile(filePath.toStdString(), grasp_); !written.ok()) {
        if (error != nullptr) {
            *error = QString::fromStdString(written.error);
        }
        return false;
    }
    const QString absolute = QFileInfo(filePath).absoluteFilePath();
    const bool renamed = absolute != filePath_;
    filePath_ = absolute;
    undoStack_->setClean();
    if (renamed) {
        emit fileChanged();
    }
    emit modifiedChanged(false);
    return true;
}

bool GraspDocument::revert(QString* error)
{
    if (filePath_.isEmpty()) {
        if (error != nullptr) {
            *error = tr("The document has never been saved.");
        }
        return false;
    }
    return load(filePath_, error);
}

QString GraspDocument::displayName() const
{
    if (filePath_.isEmpty()) {
        return grasp_.name.empty() ? tr("Untitled") : QString::fromStdString(grasp_.name);
    }
    return QFileInfo(filePath_).fileName();
}

bool GraspDocument::isModified() const
{
    return !undoStack_->isClean();
}

// ---- selection ---------------------------------------------------------------------------

bool GraspDocument::isValidRef(const GraspRef& ref) const
{
    const auto& fingers = grasp_.fingers;
    switch (ref.kind) {
    case RefKind::None:
    case RefKind::Object:
        return true;
    case RefKind::CentreOfMass:
        return grasp_.load.mass > 0.0; // drawn, and grabbed, only when the object has a weight
    case RefKind::OutlineHandle:
        return ref.handle >= 0 &&
               ref.handle < static_cast<int>(outlineHandles(grasp_.objectShape, grasp_.objectPose).size());
    case RefKind::Finger:
        return ref.finger >= 0 && ref.finger < static_cast<int>(fingers.size());
    case RefKind::Joint:
    case RefKind::LinkEnd:
        return ref.finger >= 0 && ref.finger < static_cast<int>(fingers.size()) && ref.joint >= 0 &&
               ref.joint < static_cast<int>(fingers[ref.finger].joints.size());
    case RefKind::Contact: {
        if (ref.finger < 0 || ref.finger >= static_cast<int>(fingers.size())) {
            return false;
        }
        const Finger& f = fingers[ref.finger];
        if (ref.joint < -1 || ref.joint >= static_cast<int>(f.joints.size())) {
            return false;
        }
        const auto& list = ref.joint < 0 ? f.baseContacts : f.joints[ref.joint].link.contacts;
        return ref.contact >= 0 && ref.contact < static_cast<int>(list.size());
    }
    }
    return false;
}

void GraspDocument::setSelection(const GraspRef& ref)
{
    const GraspRef valid = isValidRef(ref) ? ref : GraspRef{};
    if (valid == selection_) {
        return;
    }
    selection_ = valid;
    emit selectionChanged();
}

// ---- setters -----------------------------------------------------------------------------

void GraspDocument::setKeepFingersClosed(bool on)
{
    if (keepFingersClosed_ != on) {
        keepFingersClosed_ = on;
        emit keepFingersClosedChanged(on);
    }
}

bool GraspDocument::setObjectPose(const Pose2& pose)
{
    if (grasp_.objectPose == pose) {
        return false;
    }
    grasp_.objectPose = pose;
    changed(false);
    return true;
}

bool GraspDocument::setFingerBase(int finger, const Pose2& base)
{
    Pose2& b = grasp_.fingers.at(finger).base;
    if (b == base) {
        return false;
    }
    b = base;
    changed(false);
    return true;
}

bool GraspDocument::setFingerName(int finger, const std::string& name)
{
    std::string& n = grasp_.fingers.at(finger).name;
    if (n == name) {
        return false;
    }
    n = name;
    changed(false);
    return true;
}

bool GraspDocument::setJoint(int finger, int joint, const Joint& value)
{
    Joint& j = grasp_.fingers.at(finger).joints.at(joint);
    if (j == value) {
        return false;
    }
    const bool structural = j.link.contacts.size() != value.link.contacts.size();
    j = value;
    changed(structural);
    return true;
}

bool GraspDocument::setJointValue(int finger, int joint, double q)
{
    Joint j = grasp_.fingers.at(finger).joints.at(joint);
    j.initialValue = q;
    return setJoint(finger, joint, j);
}

bool GraspDocument::setLinkLength(int finger, int joint, double length)
{
    Joint j = grasp_.fingers.at(finger).joints.at(joint);
    j.link.length = length;
    return setJoint(finger, joint, j);
}

Contact& GraspDocument::contactRef(const GraspRef& ref)
{
    Finger& f = grasp_.fingers.at(ref.finger);
    auto& list = ref.joint < 0 ? f.baseContacts : f.joints.at(ref.joint).link.contacts;
    return list.at(ref.contact);
}

const Contact& GraspDocument::contact(const GraspRef& ref) const
{
    const Finger& f = grasp_.fingers.at(ref.finger);
    const auto& list = ref.joint < 0 ? f.baseContacts : f.joints.at(ref.joint).link.contacts;
    return list.at(ref.contact);
}

bool GraspDocument::setContact(const GraspRef& ref, const Contact& value)
{
    Contact& c = contactRef(ref);
    if (c == value) {
        return false;
    }
    c = value;
    changed(false);
    return true;
}

bool GraspDocument::setContactPosition(const GraspRef& ref, double position)
{
    Contact c = contact(ref);
    c.position = position;
    return setContact(ref, c);
}

bool GraspDocument::setLoad(const ObjectLoad& load)
{
    if (grasp_.load == load) {
        return false;
    }
    grasp_.load = load;
    changed(false);
    return true;
}

bool GraspDocument::setObjectShape(const ObjectShape& shape)
{
    if (grasp_.objectShape == shape) {
        return false;
    }
    grasp_.objectShape = shape;
    changed(false);
    return true;
}

bool GraspDocument::replaceGrasp(const Grasp& grasp)
{
    if (grasp_ == grasp) {
        return false;
    }
    bool structural = grasp.fingers.size() != grasp_.fingers.size();
    for (std::size_t i = 0; !structural && i < grasp.fingers.size(); ++i) {
        const Finger& a = grasp.fingers[i];
        const Finger& b = grasp_.fingers[i];
        structural = a.joints.size() != b.joints.size() || a.baseContacts.size() != b.baseContacts.size();
        for (std::size_t j = 0; !structural && j < a.joints.size(); ++j) {
            structural = a.joints[j].link.contacts.size() != b.joints[j].link.contacts.size();
        }
    }
    grasp_ = grasp;
    changed(structural);
    return true;
}

// ---- structure ---------------------------------------------------------------------------

namespace {

/// An insertion index must lie in [0, size]: a command with a stale or wrong index throws
/// (as .at() does for the other edits) instead of writing outside the list.
void checkInsertIndex(int index, std::size_t size, const char* what)
{
    if (index < 0 || static_cast<std::size_t>(index) > size) {
        throw std::out_of_range(std::string("insert ") + what + " at " + std::to_string(index) + " of " +
                                std::to_string(size));
    }
}

} // namespace

void GraspDocument::insertFinger(int index, const Finger& finger)
{
    checkInsertIndex(index, grasp_.fingers.size(), "finger");
    grasp_.fingers.insert(grasp_.fingers.begin() + index, finger);
    changed(true);
}

Finger GraspDocument::removeFinger(int index)
{
    Finger f = grasp_.fingers.at(index);
    grasp_.fingers.erase(grasp_.fingers.begin() + index);
    changed(true);
    return f;
}

void GraspDocument::insertJoint(int finger, int index, const Joint& joint, const JointCouplingSlice* coupling)
{
    auto& joints = grasp_.fingers.at(finger).joints;
    checkInsertIndex(index, joints.size(), "joint");
    joints.insert(joints.begin() + index, joint);
    insertJointCoupling(grasp_.fingers.at(finger), static_cast<std::size_t>(index),
                        coupling != nullptr ? *coupling : JointCouplingSlice{});
    changed(true);
}

Joint GraspDocument::removeJoint(int finger, int index, JointCouplingSlice* coupling)
{
    auto& joints = grasp_.fingers.at(finger).joints;
    Joint j = joints.at(index);
    const JointCouplingSlice slice = removeJointCoupling(grasp_.fingers.at(finger), static_cast<std::size_t>(index));
    if (coupling != nullptr) {
        *coupling = slice;
    }
    joints.erase(joints.begin() + index);
    changed(true);
    return j;
}

void GraspDocument::insertContact(const GraspRef& ref, const Contact& contact)
{
    Finger& f = grasp_.fingers.at(ref.finger);
    auto& list = ref.joint < 0 ? f.baseContacts : f.joints.at(ref.joint).link.contacts;
    checkInsertIndex(ref.contact, list.size(), "contact");
    list.insert(list.begin() + ref.contact, contact);
    changed(true);
}

Contact GraspDocument::removeContact(const GraspRef& ref)
{
    Finger& f = grasp_.fingers.at(ref.finger);
    auto& list = ref.joint < 0 ? f.baseContacts : f.joints.at(ref.joint).link.contacts;
    Contact c = list.at(ref.contact);
    list.erase(list.begin() + ref.contact);
    changed(true);
    return c;
}

} // namespace prehensile::widgets
