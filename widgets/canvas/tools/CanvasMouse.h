#pragma once

#include <Eigen/Core>
#include <QPointF>

namespace prehensile::widgets {

/// A mouse position as a tool sees it: in pixels and in model units (m).
struct CanvasMouse {
    QPointF px;
    Eigen::Vector2d model = Eigen::Vector2d::Zero();
    Qt::KeyboardModifiers modifiers;
};

} // namespace prehensile::widgets
