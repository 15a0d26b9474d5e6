#pragma once

#include "canvas/CanvasState.h"
#include "model/Grasp.h"

#include <QPainterPath>

class QPainter;

namespace prehensile::widgets {

/// The palm and the grasp base frame at the origin: the grasp's palm plate when it has one (file
/// format version 7), else a plate joining the finger bases.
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
