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
    QPainterPath hull_; ///< m
    double width_ = 0.008;
};

} // namespace prehensile::widgets
