#pragma once

#include "canvas/CanvasState.h"
#include "model/Grasp.h"

#include <QPainterPath>

class QPainter;

namespace prehensile::widgets {

/// The palm (a plate joining the finger bases) and the grasp base frame at the origin.
class PalmItem {
public:
    void syncWithModel(const Grasp& grasp);
    void paint(QPainter& painter, const CanvasState& state) const;
    void paintBaseFrame(QPainter& painter, const CanvasState& state) const;

private:
    QPainterPath hull_;  ///< mm
    double width_ = 8.0; ///< mm
};

} // namespace prehensile::widgets
