#include "canvas/ObjectItem.h"

#include "geometry/Transform2.h"

#include <QPainter>
#include <QTransform>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

QPainterPath roundedPolygon(const std::vector<Eigen::Vector2d>& vertices, double radius)
{
    QPainterPath path;
    const int n = static_cast<int>(vertices.size());
    if (n < 3) {
        return path;
    }
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d prev = vertices[(k + n - 1) % n];
        const Eigen::Vector2d cur = vertices[k];
        const Eigen::Vector2d next = vertices[(k + 1) % n];
        const double cut = std::min({radius, 0.5 * (cur - prev).norm(), 0.5 * (next - cur).norm()});
        const Eigen::Vector2d a = cur + (prev - cur).normalized() * cut;
        const Eigen::Vector2d b = cur + (next - cur).normalized() * cut;
        if (k == 0) {
            path.moveTo(a.x(), a.y());
        } else {
            path.lineTo(a.x(), a.y());
        }
        path.quadTo(cur.x(), cur.y(), b.x(), b.y());
    }
    path.closeSubpath();
    return path;
}

} // namespace

void ObjectItem::syncWithModel(const Grasp& grasp)
{
    origin_ = {grasp.objectPose.x, grasp.objectPose.y};
    theta_ = grasp.objectPose.theta;
    const ObjectShape& s = grasp.objectShape;
    QPainterPath local;
    switch (s.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        local.addEllipse(QPointF(0.0, 0.0), s.radius, s.radius);
        break;
    case OutlineKind::Ellipse:
        local.addEllipse(QPointF(0.0, 0.0), s.semiAxisX, s.semiAxisY);
        break;
    case OutlineKind::Stadium: {
        const double h = 0.5 * s.length;
        const double r = s.radius;
        local.addRoundedRect(QRectF(-h - r, -r, 2.0 * (h + r), 2.0 * r), r, r);
        break;
    }
    case OutlineKind::RoundedPolygon:
        local = roundedPolygon(s.vertices, s.radius);
        break;
    }
    // Outline frame in the object frame, object frame in the base frame.
    const Transform2 t = fromPose(grasp.objectPose) * fromPose(s.placement);
    const QTransform q(t(0, 0), t(1, 0), t(0, 1), t(1, 1), t(0, 2), t(1, 2));
    outline_ = q.map(local);
}

void ObjectItem::paintOutline(QPainter& painter, const CanvasState& state) const
{
    if (outline_.isEmpty()) {
        return;
    }
    const ViewTransform& v = state.view;
    const QTransform toPx(v.scale, 0.0, 0.0, -v.scale, v.origin.x(), v.origin.y());
    const QPainterPath path = toPx.map(outline_);
    painter.setPen(QPen(state.palette.objectStroke, 1.6));
    painter.setBrush(state.palette.objectFill);
    painter.drawPath(path);
    painter.setBrush(Qt::NoBrush);
}

void ObjectItem::paintFrame(QPainter& painter, const CanvasState& state) const
{
    const CanvasPalette& p = state.palette;
    const QPointF o = state.view.toPx(origin_);
    const QPointF ux(std::cos(theta_), -std::sin(theta_));
    const QPointF uy(-std::sin(theta_), -std::cos(theta_));
    const bool selected = state.selection.kind == RefKind::Object;
    const bool hovered = state.hover.kind == RefKind::Object;
    if (selected || hovered) {
        QColor glow = selected ? p.selection : p.hover;
        glow.setAlpha(100);
        painter.setPen(Qt::NoPen);
        painter.setBrush(glow);
        painter.drawEllipse(o, handleRadius + 6.0, handleRadius + 6.0);
    }
    auto axis = [&](const QPointF& u, const QColor& colour, const QString& label) {
        const QPointF tip = o + u * axisLength;
        const QPointF w(-u.y(), u.x());
        painter.setPen(QPen(colour, 2.0, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(o, tip - u * 5.0);
        QPolygonF head;
        head << tip << tip - u * 8.0 + w * 3.5 << tip - u * 8.0 - w * 3.5;
        painter.setPen(Qt::NoPen);
        painter.setBrush(colour);
        painter.drawPolygon(head);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(colour);
        painter.drawText(QRectF(tip.x() + u.x() * 8.0 - 10.0, tip.y() + u.y() * 8.0 - 8.0, 20.0, 16.0), Qt::AlignCenter,
                         label);
    };
    axis(ux, p.frameX, QStringLiteral("x"));
    axis(uy, p.frameY, QStringLiteral("y"));
    painter.setPen(QPen(p.text, 1.5));
    painter.setBrush(selected ? p.selection : p.jointFill);
    painter.drawEllipse(o, handleRadius, handleRadius);
    painter.setBrush(p.text);
    painter.drawEllipse(o, 1.6, 1.6);
    painter.setBrush(Qt::NoBrush);
}

} // namespace prehensile::widgets
