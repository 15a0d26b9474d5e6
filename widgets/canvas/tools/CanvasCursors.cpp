#include "canvas/tools/CanvasCursors.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

QCursor CanvasCursors::rotate()
{
    static const QCursor cursor = [] {
        QPixmap pixmap(24, 24);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        QPainterPath arc;
        arc.arcMoveTo(QRectF(5, 5, 14, 14), 200.0);
        arc.arcTo(QRectF(5, 5, 14, 14), 200.0, 250.0);
        QPolygonF head;
        head << QPointF(12.5, 1.0) << QPointF(17.5, 5.0) << QPointF(12.5, 9.0);
        for (const auto& [colour, width] : {std::pair{QColor(Qt::white), 4.0}, std::pair{QColor(Qt::black), 1.8}}) {
            p.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
            p.setBrush(Qt::NoBrush);
            p.drawPath(arc);
            p.setPen(QPen(colour, width - 1.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.setBrush(colour);
            p.drawPolygon(head);
        }
        return QCursor(pixmap, 12, 12);
    }();
    return cursor;
}

QCursor CanvasCursors::along(const Eigen::Vector2d& direction)
{
    // Screen angle of the direction (y down), folded to [0, 180).
    double angle = std::atan2(-direction.y(), direction.x()) * 180.0 / std::numbers::pi;
    angle = std::fmod(angle + 360.0, 180.0);
    if (angle < 22.5 || angle >= 157.5) {
        return Qt::SizeHorCursor;
    }
    if (angle < 67.5) {
        return Qt::SizeFDiagCursor;
    }
    if (angle < 112.5) {
        return Qt::SizeVerCursor;
    }
    return Qt::SizeBDiagCursor;
}

} // namespace prehensile::widgets
