#pragma once

#include "canvas/overlays/CanvasOverlay.h"

namespace prehensile::widgets {

class GraspDocument;
class LayoutChecker;

/// The live layout findings on the canvas: links and palm discs that penetrate the object or
/// each other filled red (warnings amber), contacts with a gap or a normal mismatch ringed, and a
/// marker at each finding's place. The finding picked in the Checks dock is emphasised.
class LayoutOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    LayoutOverlay(GraspDocument* document, LayoutChecker* checker, QObject* parent = nullptr);

    void paint(QPainter& painter, const CanvasState& state) const override;
    QString toolTipAt(const QPointF& px, const CanvasState& state) const override;

private:
    GraspDocument* document_;
    LayoutChecker* checker_;
};

} // namespace prehensile::widgets
