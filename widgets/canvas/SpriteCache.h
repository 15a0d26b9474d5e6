#pragma once

#include <QColor>
#include <QPixmap>

class QPainter;

namespace prehensile::widgets {

/// Antialiased circles (joint and contact handles) rendered once and blitted: a canvas with
/// dozens of them repaints on every drag move, and a blit costs far less than a curve fill.
class SpriteCache {
public:
    /// Draws a disc of `radius` px centred at `centre`, with an outline and an optional centre dot.
    static void drawDisc(QPainter& painter, const QPointF& centre, double radius, const QColor& fill,
                         const QColor& stroke, double strokeWidth, double dotRadius = 0.0);
};

} // namespace prehensile::widgets
