#include "canvas/SpriteCache.h"

#include "canvas/PixelLimits.h"

#include <QHash>
#include <QPainter>
#include <cmath>

namespace prehensile::widgets {

void SpriteCache::drawDisc(QPainter& painter, const QPointF& centre, double radius, const QColor& fill,
                           const QColor& stroke, double strokeWidth, double dotRadius)
{
    if (!isDrawable(centre) || !(radius < maxDrawnPixel)) {
        return; // far off the screen (or not a number): nothing of it would show
    }
    static QHash<QString, QPixmap> cache;
    const double r = std::round(radius * 4.0) / 4.0;
    const qreal dpr = painter.device() != nullptr ? painter.device()->devicePixelRatioF() : 1.0;
    const QString key = QStringLiteral("%1|%2|%3|%4|%5|%6")
                            .arg(r)
                            .arg(fill.rgba())
                            .arg(stroke.rgba())
                            .arg(strokeWidth)
                            .arg(dotRadius)
                            .arg(dpr);
    auto it = cache.find(key);
    const double half = std::ceil(r + strokeWidth + 1.0);
    if (it == cache.end()) {
        if (cache.size() > 256) {
            cache.clear();
        }
        QPixmap pixmap(QSize(int(2 * half * dpr), int(2 * half * dpr)));
        pixmap.setDevicePixelRatio(dpr);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(strokeWidth > 0.0 ? QPen(stroke, strokeWidth) : QPen(Qt::NoPen));
        p.setBrush(fill);
        p.drawEllipse(QPointF(half, half), r, r);
        if (dotRadius > 0.0) {
            p.setPen(Qt::NoPen);
            p.setBrush(stroke);
            p.drawEllipse(QPointF(half, half), dotRadius, dotRadius);
        }
        p.end();
        it = cache.insert(key, pixmap);
    }
    painter.drawPixmap(QPointF(centre.x() - half, centre.y() - half), *it);
}

} // namespace prehensile::widgets
