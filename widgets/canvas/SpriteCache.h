#pragma once

#include <QColor>
#include <QPixmap>

class QPainter;

namespace prehensile::widgets {

/// Antialiased circles (joint and contact handles, finding markers) rendered once and blitted: a canvas with
/// dozens of them repaints on every drag move, and a blit costs far less than a curve fill.
class SpriteCache {
public:
    /// Draws a disc of `radius` px centred at `centre`, with an outline and an optional centre dot.
    static void drawDisc(QPainter& painter, const QPointF& centre, double radius, const QColor& fill,
                         const QColor& stroke, double strokeWidth, double dotRadius = 0.0);
    /// Draws a layout finding's marker: a disc of `radius` px in `fill`, ringed white, with a white
    /// exclamation mark.
    static void drawWarningMarker(QPainter& painter, const QPointF& centre, double radius, const QColor& fill);
};

} // namespace prehensile::widgets
