#pragma once

#include <QPointF>
#include <QRectF>
#include <cmath>

namespace prehensile::widgets {

/// The pixel coordinates anything drawn from the model may be given to QPainter. The raster
/// engine converts image and text positions to int without a check (a sprite at 1e300 px was a
/// crash) and clips paths to its own fixed-point range; a grasp the loader accepts may lie
/// 1e300 m from the origin. Images and text are culled in double outside this range (NaN is
/// outside too); it is a thousand screens wide, so nothing visible is ever culled.
inline constexpr double maxDrawnPixel = 1.0e6;

inline bool isDrawable(const QPointF& p)
{
    return std::abs(p.x()) <= maxDrawnPixel && std::abs(p.y()) <= maxDrawnPixel;
}

inline bool isDrawable(const QRectF& r)
{
    return isDrawable(r.topLeft()) && isDrawable(r.bottomRight());
}

} // namespace prehensile::widgets
