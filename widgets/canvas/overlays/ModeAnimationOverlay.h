#pragma once

#include "canvas/overlays/CanvasOverlay.h"

namespace prehensile::widgets {

class GraspDocument;
class ModeAnimator;

/// Draws the animated frame of an eigenmode: the grasp at rest faded, and over it the object,
/// its outline and frame, every link, joint and contact where the animator placed them.
class ModeAnimationOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    ModeAnimationOverlay(GraspDocument* document, ModeAnimator* animator, QObject* parent = nullptr);

    void paint(QPainter& painter, const CanvasState& state) const override;

private:
    GraspDocument* document_;
    ModeAnimator* animator_;
};

} // namespace prehensile::widgets
