#pragma once

#include "document/GraspRef.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>

class QUndoStack;

namespace prehensile {
struct JointCouplingSlice;
}

namespace prehensile::widgets {

/// The open project: owns the Grasp, its QUndoStack, the selection and the cached Analysis.
///
/// Setters return whether they changed anything; one that did emits graspChanged() (and
/// structureChanged() when fingers, joints or contacts were added or removed), marks the
/// analysis stale and schedules a single recompute for the next event-loop pass, which emits
/// analysisChanged(). Commands call the setters; views never change the grasp directly.
class GraspDocument : public QObject {
    Q_OBJECT
public:
    explicit GraspDocument(QObject* parent = nullptr);
    ~GraspDocument() override;

    const Grasp& grasp() const { return grasp_; }
    /// The analysis of the current grasp; recomputes first if it is stale.
    const Analysis& analysis();
    bool analysisStale() const { return stale_; }
    QUndoStack* undoStack() const { return undoStack_.get(); }

    // Files. load() keeps the current document when the file cannot be read. When the loader
    // changed values (LoadResult::notes: a kappa_o taken from the outline), `notes` gets them and
    // the document is modified.
    bool load(const QString& filePath, QString* error, QStringList* notes = nullptr);
    bool save(const QString& filePath, QString* error);
    bool revert(QString* error);
    void reset(const Grasp& grasp, const QString& filePath = {});
    /// Takes over work recovered after a crash: like reset(), but the document stays modified
    /// (no undo state matches a file), so Save writes to filePath and closing asks first.
    void restoreRecovered(const Grasp& grasp, const QString& filePath);
    QString filePath() const { return filePath_; }
    QString displayName() const;
    bool isModified() const;

    // Selection and hover (not part of the undo history).
    GraspRef selection() const { return selection_; }
    void setSelection(const GraspRef& ref);
    bool isValidRef(const GraspRef& ref) const;

    /// "Keep fingers on the object" (Edit menu): the commands that move the object, a finger base,
    /// a link length or the outline re-place the fingers as part of the same undo step.
    bool keepsFingersClosed() const { return keepFingersClosed_; }
    void setKeepFingersClosed(bool on);
    /// A command could not keep the fingers on the object: the reason, for the status bar.
    void reportKeepClosedProblem(const QString& problem) { emit keepClosedProblem(problem); }
    /// A command kept the fingers on the object: the values it changed, for the status bar.
    void reportKeepClosedChanges(const QString& changes) { emit keepClosedChanges(changes); }

    // Setters used by commands.
    bool setObjectPose(const Pose2& pose);
    bool setFingerBase(int finger, const Pose2& base);
    bool setFingerName(int finger, const std::string& name);
    bool setJoint(int finger, int joint, const Joint& value);
    bool setJointValue(int finger, int joint, double q);
    bool setLinkLength(int finger, int joint, double length);
    bool setContact(const GraspRef& ref, const Contact& value);
    bool setContactPosition(const GraspRef& ref, double position);
    bool setObjectShape(const ObjectShape& shape);
    /// The object's mass, centre of mass, gravity and external wrench.
    bool setLoad(const ObjectLoad& load);
    /// Replaces the whole grasp (balance forces, snap, scale the internal force); structural
    /// when the fingers, joints or contacts differ in number.
    bool replaceGrasp(const Grasp& grasp);

    void insertFinger(int index, const Finger& finger);
    Finger removeFinger(int index);
    /// A joint comes and goes with its share of the finger's joint_stiffness and tendon radii
    /// (model/JointCouplingSlice.h): `coupling` puts it back (zeros when null) or receives it.
    void insertJoint(int finger, int index, const Joint& joint, const JointCouplingSlice* coupling = nullptr);
    Joint removeJoint(int finger, int index, JointCouplingSlice* coupling = nullptr);
    void insertContact(const GraspRef& ref, const Contact& contact);
    Contact removeContact(const GraspRef& ref);

    const Contact& contact(const GraspRef& ref) const;

    /// A fresh serial for one interactive gesture (a drag, a slider drag): commands pushed with
    /// the same serial merge into one undo step.
    int nextGestureSerial() { return ++gestureSerial_; }

    /// Recomputes now if stale (tests and benchmarks call this instead of spinning the loop).
    void recomputeNow();

signals:
    void graspChanged();
    void structureChanged();
    void analysisChanged();
    void selectionChanged();
    void fileChanged();
    void modifiedChanged(bool modified);
    void keepFingersClosedChanged(bool on);
    void keepClosedProblem(const QString& problem);
    void keepClosedChanges(const QString& changes);

private:
    void changed(bool structural);
    void recompute();
    Contact& contactRef(const GraspRef& ref);

    Grasp grasp_;
    Analysis analysis_;
    bool stale_ = true;
    bool recomputeScheduled_ = false;
    std::unique_ptr<QUndoStack> undoStack_;
    QString filePath_;
    GraspRef selection_;
    int gestureSerial_ = 0;
    bool keepFingersClosed_ = false;
    bool followOutline_ = true; ///< apply the outline's curvatures after an edit (not on load)
};

} // namespace prehensile::widgets
