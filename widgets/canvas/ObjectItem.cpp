#include "canvas/ObjectItem.h"

#include "canvas/PixelLimits.h"

#include "canvas/overlays/OverlayPainting.h"
#include "geometry/ObjectOutline.h"
#include "geometry/Transform2.h"

#include <QPainter>
#include <QTransform>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

/// The halo under a hovered or selected handle.
void paintGlow(QPainter& painter, const QPointF& centre, double radius, const CanvasPalette& p, bool selected)
{
    QColor glow = selected ? p.selection : p.hover;
    glow.setAlpha(110);
    painter.setPen(Qt::NoPen);
    painter.setBrush(glow);
    painter.drawEllipse(centre, radius, radius);
}

} // namespace

void ObjectItem::syncWithModel(const Grasp& grasp)
{
    origin_ = {grasp.objectPose.x, grasp.objectPose.y};
    theta_ = grasp.objectPose.theta;
    outline_ = QPainterPath();
    handles_ = outlineHandles(grasp.objectShape, grasp.objectPose);
    if (grasp.objectShape.kind == OutlineKind::None) {
        return;
    }
    // The exact outline of the core (arcs and segments, or the ellipse) as a fine polygon, in the
    // base frame: what the layout checks and the curvatures use is what is drawn.
    const std::vector<Eigen::Vector2d> points = ObjectOutline(grasp).tessellate(1e-6);
    if (points.size() < 3) {
        return;
    }
    QPolygonF polygon;
    polygon.reserve(static_cast<qsizetype>(points.size()));
    for (const Eigen::Vector2d& p : points) {
        polygon << QPointF(p.x(), p.y());
    }
    outline_.addPolygon(polygon);
    outline_.closeSubpath();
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
        paintGlow(painter, o, handleRadius + 6.0, p, selected);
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
        if (const QRectF box(tip.x() + u.x() * 8.0 - 10.0, tip.y() + u.y() * 8.0 - 8.0, 20.0, 16.0); isDrawable(box)) {
            painter.drawText(box, Qt::AlignCenter, label);
        }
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

void ObjectItem::paintHandles(QPainter& painter, const CanvasState& state) const
{
    const CanvasPalette& p = state.palette;
    for (std::size_t k = 0; k < handles_.size(); ++k) {
        const QPointF c = state.view.toPx(handles_[k].point);
        const GraspRef ref = GraspRef::outlineHandle(static_cast<int>(k));
        const bool selected = state.selection == ref;
        const bool hovered = state.hover == ref;
        if (selected || hovered) {
            paintGlow(painter, c, outlineHandleRadius + 5.0, p, selected);
        }
        const double r = outlineHandleRadius;
        painter.setPen(QPen(p.objectStroke, 1.4));
        painter.setBrush(selected ? p.selection : p.background);
        if (handles_[k].role == OutlineHandleRole::Vertex) {
            QPolygonF diamond;
            diamond << c + QPointF(0.0, -r - 1.0) << c + QPointF(r + 1.0, 0.0) << c + QPointF(0.0, r + 1.0)
                    << c + QPointF(-r - 1.0, 0.0);
            painter.drawPolygon(diamond);
        } else {
            painter.drawRect(QRectF(c.x() - r, c.y() - r, 2.0 * r, 2.0 * r));
        }
    }
    painter.setBrush(Qt::NoBrush);
}

void ObjectItem::syncLoads(const Grasp& grasp)
{
    const Transform2 pose = fromPose(grasp.objectPose);
    const ObjectLoad& load = grasp.load;
    mass_ = load.mass;
    centreOfMass_ = pose.topLeftCorner<2, 2>() * load.centreOfMass + pose.topRightCorner<2, 1>();
    weight_ = load.mass * load.gravity;
    externalForce_ = pose.topLeftCorner<2, 2>() * load.externalWrench.head<2>();
    externalMoment_ = load.externalWrench.z();
}

void ObjectItem::paintLoads(QPainter& painter, const CanvasState& state, double metresPerNewton) const
{
    const CanvasPalette& p = state.palette;
    const auto arrowPx = [&](const Eigen::Vector2d& force) {
        // On the contact forces' scale, never shorter than its head nor longer than the view.
        const double length = metresPerNewton > 0.0 ? state.view.toPxLength(force.norm() * metresPerNewton) : 40.0;
        return std::clamp(length, 16.0, 4000.0);
    };
    painter.save();
    if (externalForce_.norm() > 0.0) {
        const QPointF o = state.view.toPx(origin_);
        const Eigen::Vector2d u = externalForce_.normalized();
        const QPointF tip = o + QPointF(u.x(), -u.y()) * arrowPx(externalForce_);
        OverlayPainting::arrow(painter, o, tip, p.load, 2.0, 10.0);
        if (const QRectF box(tip + QPointF(6.0, -16.0), QSizeF(90.0, 16.0)); isDrawable(box)) {
            painter.setPen(p.load);
            painter.drawText(box, Qt::AlignLeft | Qt::AlignVCenter,
                             QStringLiteral("%1 N").arg(externalForce_.norm(), 0, 'g', 3));
        }
    }
    if (externalMoment_ != 0.0) {
        const double sweep = externalMoment_ > 0.0 ? 1.6 : -1.6;
        OverlayPainting::momentArc(painter, state.view.toPx(origin_), 22.0, -std::numbers::pi / 2.0 - sweep / 2.0,
                                   sweep, p.load, 2.0);
    }
    if (hasWeight()) {
        const QPointF c = state.view.toPx(centreOfMass_);
        const Eigen::Vector2d u = weight_.normalized();
        const QPointF tip = c + QPointF(u.x(), -u.y()) * (arrowPx(weight_) + massHandleRadius);
        OverlayPainting::arrow(painter, c + QPointF(u.x(), -u.y()) * massHandleRadius, tip, p.load, 2.5, 11.0);
        const bool selected = state.selection.kind == RefKind::CentreOfMass;
        const bool hovered = state.hover.kind == RefKind::CentreOfMass;
        if (selected || hovered) {
            paintGlow(painter, c, massHandleRadius + 5.0, p, selected);
        }
        // The centre-of-mass symbol: a disc with two opposite quarters filled.
        const double r = massHandleRadius;
        const QRectF disc(c.x() - r, c.y() - r, 2.0 * r, 2.0 * r);
        painter.setPen(QPen(p.load, 1.5));
        painter.setBrush(selected ? p.selection : p.background);
        painter.drawEllipse(disc);
        painter.setPen(Qt::NoPen);
        painter.setBrush(p.load);
        painter.drawPie(disc, 0, 90 * 16);
        painter.drawPie(disc, 180 * 16, 90 * 16);
        painter.setBrush(Qt::NoBrush);
        if (const QRectF box(tip + QPointF(8.0, -8.0), QSizeF(120.0, 16.0)); isDrawable(box)) {
            painter.setPen(p.load);
            painter.drawText(box, Qt::AlignLeft | Qt::AlignVCenter,
                             QStringLiteral("%1 g, %2 N").arg(mass_ * 1e3, 0, 'g', 3).arg(weight_.norm(), 0, 'g', 3));
        }
    }
    painter.restore();
}

} // namespace prehensile::widgets
