#include "canvas/ContactItem.h"

#include "canvas/SpriteCache.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

/// A point at arc length s along a surface through the contact with curvature kappa whose
/// centre lies at -normal / kappa (the surface bends away from `normal` when kappa > 0).
Eigen::Vector2d arcPoint(const Eigen::Vector2d& p, const Eigen::Vector2d& n, const Eigen::Vector2d& t, double kappa,
                         double s)
{
    const double phi = kappa * s;
    if (std::abs(phi) < 1e-9) {
        return p + s * t;
    }
    return p + ((std::cos(phi) - 1.0) / kappa) * n + (std::sin(phi) / kappa) * t;
}

QPainterPath arcPath(const ViewTransform& v, const Eigen::Vector2d& p, const Eigen::Vector2d& n,
                     const Eigen::Vector2d& t, double kappa)
{
    // Half the arc: 6 mm of surface, at most 70 degrees of it, at least 14 px on screen.
    double half = std::max(0.006, v.toModelLength(14.0));
    if (kappa != 0.0) {
        half = std::min(half, (70.0 * std::numbers::pi / 180.0) / std::abs(kappa));
    }
    QPainterPath path;
    constexpr int steps = 14;
    for (int k = 0; k <= steps; ++k) {
        const double s = -half + 2.0 * half * k / steps;
        const QPointF q = v.toPx(arcPoint(p, n, t, kappa, s));
        if (k == 0) {
            path.moveTo(q);
        } else {
            path.lineTo(q);
        }
    }
    return path;
}

void drawArrow(QPainter& painter, const QPointF& from, const QPointF& to, const QColor& colour, double width)
{
    const QPointF d = to - from;
    const double length = std::hypot(d.x(), d.y());
    if (!(length >= 1.0) || !std::isfinite(length)) { // NaN and infinity too: nothing to draw
        return;
    }
    const QPointF u = d / length;
    const QPointF w(-u.y(), u.x());
    const double head = std::min(10.0, 0.45 * length);
    painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(from, to - u * head * 0.6);
    QPolygonF tip;
    tip << to << to - u * head + w * head * 0.42 << to - u * head - w * head * 0.42;
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawPolygon(tip);
    painter.setBrush(Qt::NoBrush);
}

} // namespace

void ContactItem::syncWithModel(const Contact& contact, const Transform2& frame, const GraspRef& ref)
{
    ref_ = ref;
    point_ = frame.topRightCorner<2, 1>();
    normal_ = frame.block<2, 1>(0, 0);
    tangent_ = frame.block<2, 1>(0, 1);
    kappaFinger_ = contact.kappaFinger;
    kappaObject_ = contact.kappaObject;
    force_ = contact.normalForce;
    tangentialForce_ = contact.tangentialForce;
    model_ = contact.model;
}

void ContactItem::paint(QPainter& painter, const CanvasState& state, double metresPerNewton, bool detailed) const
{
    const ViewTransform& v = state.view;
    const CanvasPalette& pal = state.palette;
    const QPointF p = v.toPx(point_);
    const bool selected = state.selection == ref_;
    const bool hovered = state.hover == ref_;

    // Local geometry: the link surface bends away from the object (centre at -n / kappa_f), the
    // object surface bends the other way (centre at +n / kappa_o).
    painter.setBrush(Qt::NoBrush);
    if (detailed || selected || hovered) {
        painter.setPen(QPen(pal.fingerSurface, 2.2, Qt::SolidLine, Qt::RoundCap));
        painter.drawPath(arcPath(v, point_, normal_, tangent_, kappaFinger_));
        painter.setPen(QPen(pal.objectSurface, 2.2, Qt::SolidLine, Qt::RoundCap));
        painter.drawPath(arcPath(v, point_, -normal_, tangent_, kappaObject_));
    }

    // The normal, and the force the link applies to the object along it.
    const double arrow = std::max(v.toPxLength(force_ * metresPerNewton), 8.0);
    const QPointF n(normal_.x(), -normal_.y());
    QColor normal = pal.normal;
    normal.setAlpha(150);
    if (detailed || selected || hovered) {
        painter.setPen(QPen(normal, 1.0));
        painter.drawLine(p - n * 10.0, p + n * (arrow + 10.0));
    }
    drawArrow(painter, p, p + n * arrow, pal.force, 2.2);
    if (tangentialForce_ != 0.0) {
        // The friction force along the link surface's tangent, on the normal force's scale.
        const QPointF t(tangent_.x(), -tangent_.y());
        const double length = v.toPxLength(std::abs(tangentialForce_) * metresPerNewton);
        drawArrow(painter, p, p + t * (tangentialForce_ > 0.0 ? length : -length), pal.force.lighter(135), 1.8);
    }
    if (model_ != ContactModel::Sliding) {
        // On the link side of the contact, clear of the handle: a wheel rolls, a hatched pad sticks.
        const QPointF centre = p - n * (handleRadius + 8.0);
        QColor mark = pal.fingerSurface.darker(115);
        painter.save();
        painter.setRenderHint(QPainter::Antialiasing, true);
        if (model_ == ContactModel::Rolling) {
            constexpr double r = 6.0;
            painter.setPen(QPen(mark, 1.4));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(centre, r, r);
            for (int k = 0; k < 3; ++k) {
                const double a = k * std::numbers::pi / 3.0;
                const QPointF d(r * std::cos(a), r * std::sin(a));
                painter.drawLine(centre - d, centre + d);
            }
        } else {
            const QPointF t(tangent_.x(), -tangent_.y());
            QPolygonF pad;
            pad << centre - t * 9.0 - n * 3.0 << centre + t * 9.0 - n * 3.0 << centre + t * 9.0 + n * 3.0
                << centre - t * 9.0 + n * 3.0;
            painter.setPen(QPen(mark, 1.2));
            painter.setBrush(QBrush(mark, Qt::BDiagPattern));
            painter.drawPolygon(pad);
        }
        painter.restore();
    }

    if (selected || hovered) {
        QColor glow = selected ? pal.selection : pal.hover;
        glow.setAlpha(selected ? 150 : 120);
        SpriteCache::drawDisc(painter, p, handleRadius + 6.0, glow, glow, 0.0);
    }
    SpriteCache::drawDisc(painter, p, handleRadius, selected ? pal.selection : pal.jointFill, pal.force.darker(130),
                          1.5);
}

} // namespace prehensile::widgets
