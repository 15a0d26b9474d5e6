#include "canvas/SpriteCache.h"

#include "canvas/PixelLimits.h"

#include <QHash>
#include <QPainter>
#include <cmath>
#include <functional>

namespace prehensile::widgets {

namespace {

/// Blits the sprite named `key`, 2 half x 2 half px round `centre`, painting it first with
/// `paint` (centre at (half, half)) when it is not in the cache.
void drawSprite(QPainter& painter, const QPointF& centre, const QString& key, double half,
                const std::function<void(QPainter&)>& paint)
{
    static QHash<QString, QPixmap> cache;
    const qreal dpr = painter.device() != nullptr ? painter.device()->devicePixelRatioF() : 1.0;
    const QString fullKey = key + QLatin1Char('|') + QString::number(dpr);
    auto it = cache.find(fullKey);
    if (it == cache.end()) {
        if (cache.size() > 256) {
            cache.clear();
        }
        QPixmap pixmap(QSize(int(2 * half * dpr), int(2 * half * dpr)));
        pixmap.setDevicePixelRatio(dpr);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        paint(p);
        p.end();
        it = cache.insert(fullKey, pixmap);
    }
    painter.drawPixmap(QPointF(centre.x() - half, centre.y() - half), *it);
}

} // namespace

void SpriteCache::drawDisc(QPainter& painter, const QPointF& centre, double radius, const QColor& fill,
                           const QColor& stroke, double strokeWidth, double dotRadius)
{
    if (!isDrawable(centre) || !(radius < maxDrawnPixel)) {
        return; // far off the screen (or not a number): nothing of it would show
    }
    const double r = std::round(radius * 4.0) / 4.0;
    const QString key = QStringLiteral("disc|%1|%2|%3|%4|%5")
                            .arg(r)
                            .arg(fill.rgba())
                            .arg(stroke.rgba())
                            .arg(strokeWidth)
                            .arg(dotRadius);
    const double half = std::ceil(r + strokeWidth + 1.0);
    drawSprite(painter, centre, key, half, [&](QPainter& p) {
        p.setPen(strokeWidth > 0.0 ? QPen(stroke, strokeWidth) : QPen(Qt::NoPen));
        p.setBrush(fill);
        p.drawEllipse(QPointF(half, half), r, r);
        if (dotRadius > 0.0) {
            p.setPen(Qt::NoPen);
            p.setBrush(stroke);
            p.drawEllipse(QPointF(half, half), dotRadius, dotRadius);
        }
    });
}

void SpriteCache::drawWarningMarker(QPainter& painter, const QPointF& centre, double radius, const QColor& fill)
{
    if (!isDrawable(centre) || !(radius < maxDrawnPixel)) {
        return;
    }
    const double r = std::round(radius * 4.0) / 4.0;
    const QString key = QStringLiteral("warning|%1|%2").arg(r).arg(fill.rgba());
    const double half = std::ceil(r + 2.0);
    drawSprite(painter, centre, key, half, [&](QPainter& p) {
        const QPointF c(half, half);
        p.setPen(QPen(Qt::white, 1.5));
        p.setBrush(fill);
        p.drawEllipse(c, r, r);
        p.setPen(QPen(Qt::white, 2.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(c + QPointF(0, -r * 0.5), c + QPointF(0, r * 0.12));
        p.drawPoint(c + QPointF(0, r * 0.5));
    });
}

} // namespace prehensile::widgets
