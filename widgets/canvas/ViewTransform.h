#pragma once

#include <Eigen/Core>
#include <QPointF>
#include <QSizeF>

namespace prehensile::widgets {

/// Maps model coordinates (m, y up) to widget pixels (y down): px = origin + scale * (x, -y).
struct ViewTransform {
    double scale = 10000.0; ///< pixels per metre
    QPointF origin;         ///< pixel position of the model origin

    QPointF toPx(const Eigen::Vector2d& p) const { return {origin.x() + scale * p.x(), origin.y() - scale * p.y()}; }
    Eigen::Vector2d toModel(const QPointF& px) const
    {
        return {(px.x() - origin.x()) / scale, (origin.y() - px.y()) / scale};
    }
    double toPxLength(double metres) const { return metres * scale; }
    double toModelLength(double px) const { return px / scale; }
};

} // namespace prehensile::widgets
