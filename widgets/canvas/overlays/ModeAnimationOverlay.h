#pragma once

#include "canvas/overlays/CanvasOverlay.h"

namespace prehensile::widgets {

class GraspDocument;
class ModeAnimator;

/// Draws the animated frame of an eigenmode: the grasp at rest faded, and over it the grasp where
/// the animator placed it, drawn by the static view's own items (ObjectItem, FingerItem with its
/// link boxes and pads, ContactItem), so the moving hand is the hand the canvas shows: at
/// amplitude 0 the frame draws exactly as the static view.
class ModeAnimationOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    ModeAnimationOverlay(GraspDocument* document, ModeAnimator* animator, QObject* parent = nullptr);

    void paint(QPainter& painter, const CanvasState& state) const override;
    /// The moved grasp alone (no veil, no caption): its outline, fingers, contacts and frame.
    void paintGrasp(QPainter& painter, const CanvasState& state) const;

private:
    GraspDocument* document_;
    ModeAnimator* animator_;
};

} // namespace prehensile::widgets
