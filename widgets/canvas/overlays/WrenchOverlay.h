#pragma once

#include "canvas/overlays/CanvasOverlay.h"

namespace prehensile::widgets {

class GraspDocument;

/// The residual wrench G^fs = (f_x, f_y, m) of the contact forces, eq. (33), on the object: the
/// force as an arrow from the object frame origin and the moment as an arc about it, drawn while
/// the forces do not balance. Lengths grow with the residual relative to the sum of the normal
/// forces, so a small imbalance is visible and a large one stays on screen; the values are written
/// beside the arrow.
class WrenchOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    explicit WrenchOverlay(GraspDocument* document, QObject* parent = nullptr);

    void paint(QPainter& painter, const CanvasState& state) const override;

private:
    GraspDocument* document_;
};

} // namespace prehensile::widgets
