#include "canvas/overlays/OverlayPainting.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile::widgets::OverlayPainting {

void arrow(QPainter& painter, const QPointF& from, const QPointF& to, const QColor& colour, double width, double head)
{
    const QPointF d = to - from;
    const double len = std::hypot(d.x(), d.y());
    if (!(len >= 1e-9) || !std::isfinite(len)) { // NaN and infinity too: nothing to draw
        return;
    }
    const QPointF u = d / len;
    const QPointF n(-u.y(), u.x());
    const double h = std::min(head, 0.6 * len + 3.0);
    const QPointF base = to - u * h;
    painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(from, base);
    QPainterPath tip;
    tip.moveTo(to);
    tip.lineTo(base + n * (0.45 * h));
    tip.lineTo(base - n * (0.45 * h));
    tip.closeSubpath();
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawPath(tip);
    painter.setBrush(Qt::NoBrush);
}

void momentArc(QPainter& painter, const QPointF& centre, double radiusPx, double startRad, double sweepRad,
               const QColor& colour, double width)
{
    if (std::abs(sweepRad) < 1e-6 || radiusPx <= 0.0) {
        return;
    }
    // Screen y points down: a positive model angle is clockwise on screen, so negate for Qt.
    auto at = [&](double a) { return centre + QPointF(radiusPx * std::cos(a), -radiusPx * std::sin(a)); };
    const double headAngle = std::min(std::abs(sweepRad), 9.0 / radiusPx) * (sweepRad > 0 ? 1.0 : -1.0);
    QPainterPath path;
    const int n = std::max(8, static_cast<int>(std::abs(sweepRad) * 24.0));
    const double bodySweep = sweepRad - headAngle;
    path.moveTo(at(startRad));
    for (int i = 1; i <= n; ++i) {
        path.lineTo(at(startRad + bodySweep * i / n));
    }
    painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(path);
    const double end = startRad + sweepRad;
    const QPointF tipPoint = at(end);
    const QPointF baseMid = at(end - headAngle);
    const QPointF radial = (baseMid - centre) / radiusPx;
    const double h = std::abs(headAngle) * radiusPx;
    QPainterPath tip;
    tip.moveTo(tipPoint);
    tip.lineTo(baseMid + radial * (0.45 * h));
    tip.lineTo(baseMid - radial * (0.45 * h));
    tip.closeSubpath();
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawPath(tip);
    painter.setBrush(Qt::NoBrush);
}

QColor effectColour(double signedEffect, double relative)
{
    const double r = std::clamp(relative, 0.0, 1.0);
    const double sat = 0.35 + 0.65 * std::sqrt(r);
    // blue (helps: raises lambda_min) or red (hurts)
    const QColor strong = signedEffect >= 0.0 ? QColor(0x1c, 0x64, 0xd8) : QColor(0xd6, 0x2b, 0x2b);
    const QColor weak(0xb8, 0xbf, 0xc9);
    return QColor::fromRgbF(static_cast<float>(weak.redF() + sat * (strong.redF() - weak.redF())),
                            static_cast<float>(weak.greenF() + sat * (strong.greenF() - weak.greenF())),
                            static_cast<float>(weak.blueF() + sat * (strong.blueF() - weak.blueF())));
}

} // namespace prehensile::widgets::OverlayPainting
