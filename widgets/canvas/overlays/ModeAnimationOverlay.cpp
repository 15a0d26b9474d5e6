#include "canvas/overlays/ModeAnimationOverlay.h"

#include "canvas/ContactItem.h"
#include "canvas/FingerItem.h"
#include "canvas/ObjectItem.h"
#include "document/GraspDocument.h"
#include "presentation/ModeAnimator.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace prehensile::widgets {

ModeAnimationOverlay::ModeAnimationOverlay(GraspDocument* document, ModeAnimator* animator, QObject* parent)
    : CanvasOverlay(parent), document_(document), animator_(animator)
{
    connect(animator_, &ModeAnimator::frameChanged, this, &CanvasOverlay::changed);
}

namespace {

/// The grasp as the placement has it: the object at its moved pose, every joint at q0 + beta.
/// The contacts stay where they are on their links (their pads are part of the link); where they
/// touch after sliding is the placement's contact frame.
Grasp movedGrasp(const Grasp& g, const GraspPlacement& placement)
{
    Grasp moved = g;
    const Eigen::Vector3d pose = poseCoordinates(placement.object);
    moved.objectPose = Pose2{pose.x(), pose.y(), pose.z()};
    for (std::size_t i = 0; i < placement.fingers.size() && i < moved.fingers.size(); ++i) {
        const Eigen::VectorXd& q = placement.fingers[i].jointValues;
        std::vector<Joint>& joints = moved.fingers[i].joints;
        for (std::size_t j = 0; j < joints.size() && static_cast<Eigen::Index>(j) < q.size(); ++j) {
            joints[j].initialValue = q(static_cast<Eigen::Index>(j));
        }
    }
    return moved;
}

const Contact* contactAt(const Grasp& g, const ContactRef& r)
{
    if (r.finger < 0 || r.finger >= static_cast<int>(g.fingers.size())) {
        return nullptr;
    }
    const Finger& f = g.fingers[static_cast<std::size_t>(r.finger)];
    if (r.joint >= static_cast<int>(f.joints.size())) {
        return nullptr;
    }
    const std::vector<Contact>& list =
        r.joint < 0 ? f.baseContacts : f.joints[static_cast<std::size_t>(r.joint)].link.contacts;
    return r.contact >= 0 && r.contact < static_cast<int>(list.size()) ? &list[static_cast<std::size_t>(r.contact)]
                                                                       : nullptr;
}

} // namespace

void ModeAnimationOverlay::paintGrasp(QPainter& painter, const CanvasState& state) const
{
    const auto& placement = animator_->placement();
    if (!placement) {
        return;
    }
    // Drawn as the static view draws it, without hover or selection marks (nothing moving is picked).
    CanvasState plain = state;
    plain.hover = {};
    plain.selection = {};
    plain.shiftHeld = false;
    const Grasp moved = movedGrasp(document_->grasp(), *placement);
    ObjectItem object;
    object.syncWithModel(moved);
    object.paintOutline(painter, plain);
    for (std::size_t i = 0; i < moved.fingers.size(); ++i) {
        FingerItem finger;
        finger.syncWithModel(moved.fingers[i], static_cast<int>(i));
        finger.paint(painter, plain);
    }
    for (std::size_t i = 0; i < placement->fingers.size(); ++i) {
        for (const ContactPlacement& c : placement->fingers[i].contacts) {
            if (const Contact* contact = contactAt(moved, c.ref)) {
                ContactItem item;
                item.syncWithModel(*contact, c.fingerFrame,
                                   GraspRef::contactRef(c.ref.finger, c.ref.joint, c.ref.contact));
                item.paint(painter, plain, plain.metresPerNewton);
            }
        }
    }
    object.paintFrame(painter, plain);
}

void ModeAnimationOverlay::paint(QPainter& painter, const CanvasState& state) const
{
    if (!animator_->placement()) {
        return;
    }
    painter.save();
    // Fade the grasp at rest so the moving one stands out.
    QColor veil = state.palette.background;
    veil.setAlpha(175);
    painter.fillRect(painter.viewport(), veil);
    paintGrasp(painter, state);

    // What is shown.
    const Analysis& an = document_->analysis();
    const int p = animator_->mode();
    const Eigen::Vector3d v = an.eigenvectors.col(p);
    QString text = QObject::tr("Mode %1   λ%1 = %2   v = (%3, %4, %5)   %6")
                       .arg(p + 1)
                       .arg(an.eigenvalues(p), 0, 'g', 4)
                       .arg(v.x(), 0, 'f', 3)
                       .arg(v.y(), 0, 'f', 3)
                       .arg(v.z(), 0, 'f', 3)
                       .arg(animator_->largeMotion() ? QObject::tr("large motion") : QObject::tr("first order"));
    if (p >= 3 - an.immobilised) {
        text = QObject::tr("Mode %1   immobilised at first order by the rigid surfaces: it does not move").arg(p + 1);
    } else if (!animator_->problem().isEmpty() && animator_->largeMotion()) {
        text += QObject::tr("  (fell back to first order: %1)").arg(animator_->problem());
    }
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QFontMetricsF fm(font);
    const QRectF box(12.0, 12.0, fm.horizontalAdvance(text) + 20.0, fm.height() + 10.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0x1f, 0x2a, 0x38, 215));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(Qt::white);
    painter.drawText(box, Qt::AlignCenter, text);
    painter.restore();
}

} // namespace prehensile::widgets
