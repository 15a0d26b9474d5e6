#include "canvas/PalmItem.h"

#include "canvas/PixelLimits.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QTransform>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {

/// The farthest a base of the palm plate may lie from the origin, in mm (1000 km): the stroker
/// and QPainterPath::simplified work in doubles, and a plate 8 mm wide is still 8 mm there. A
/// base at 9e307 m is infinite in mm, and simplified() crashed on the path built from it.
constexpr double maxPlateMm = 1.0e9;

double cross(const QPointF& o, const QPointF& a, const QPointF& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain.
QPolygonF convexHull(std::vector<QPointF> points)
{
    std::sort(points.begin(), points.end(),
              [](const QPointF& a, const QPointF& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) {
        return QPolygonF(QList<QPointF>(points.begin(), points.end()));
    }
    std::vector<QPointF> hull(2 * points.size());
    std::size_t k = 0;
    for (const QPointF& p : points) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) {
            --k;
        }
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
        const QPointF& p = points[i - 1];
        while (k >= t && cross(hull[k - 2], hull[k - 1], p) <= 0) {
            --k;
        }
        hull[k++] = p;
    }
    hull.resize(k - 1);
    return QPolygonF(QList<QPointF>(hull.begin(), hull.end()));
}

/// The grasp's palm plate in mm: its mid-line stroked by its thickness with round joins and caps,
/// exactly the plate the layout checks see (every point within half the thickness of the
/// mid-line). A closed palm is a frame: its inside stays open.
QPainterPath platePath(const Palm& palm)
{
    QPolygonF line;
    for (const Eigen::Vector2d& p : palm.points) {
        const QPointF q(1000.0 * p.x(), 1000.0 * p.y());
        if (!(std::abs(q.x()) <= maxPlateMm && std::abs(q.y()) <= maxPlateMm)) {
            return {};
        }
        line << q;
    }
    QPainterPath mid;
    mid.addPolygon(line);
    if (palm.closed) {
        mid.closeSubpath();
    }
    QPainterPathStroker stroker;
    stroker.setWidth(1000.0 * palm.thickness);
    stroker.setCapStyle(Qt::RoundCap);
    stroker.setJoinStyle(Qt::RoundJoin);
    return stroker.createStroke(mid).simplified();
}

} // namespace

void PalmItem::syncWithModel(const Grasp& grasp)
{
    if (grasp.palm) {
        hull_ = platePath(*grasp.palm);
        return;
    }
    std::vector<QPointF> bases;
    double thickest = 0.0;
    for (const Finger& f : grasp.fingers) {
        // In mm: the path operations below flatten curves with an absolute tolerance. A base
        // farther than the plate can reach (an infinite mm coordinate, or one whose pad width
        // is lost in its rounding) is left out of the plate: its finger is drawn off the canvas,
        // the plate of the others where it is.
        const QPointF base(1000.0 * f.base.x, 1000.0 * f.base.y);
        if (std::abs(base.x()) <= maxPlateMm && std::abs(base.y()) <= maxPlateMm) {
            bases.push_back(base);
        }
        for (const Joint& j : f.joints) {
            thickest = std::max(thickest, j.link.thickness);
        }
    }
    width_ = 1000.0 * (thickest > 0.0 ? 1.6 * thickest : 0.008); // mm
    hull_ = QPainterPath();
    if (bases.empty()) {
        return;
    }
    const QPolygonF hull = convexHull(bases);
    // A palm plate joins the bases only when they sit roughly on a line (a hand with a palm);
    // fingers placed all around the object have no plate, only their base mounts.
    if (hull.size() > 2) {
        double area = 0.0;
        double perimeter = 0.0;
        for (int k = 0; k < hull.size(); ++k) {
            const QPointF& a = hull[k];
            const QPointF& b = hull[(k + 1) % hull.size()];
            area += 0.5 * (a.x() * b.y() - b.x() * a.y());
            perimeter += std::hypot(b.x() - a.x(), b.y() - a.y());
        }
        if (std::abs(area) > 0.25 * perimeter * width_) {
            return;
        }
    }
    QPainterPath outline;
    outline.addPolygon(hull);
    if (hull.size() > 2) {
        outline.closeSubpath();
    }
    QPainterPathStroker stroker;
    stroker.setWidth(width_);
    stroker.setCapStyle(Qt::RoundCap);
    stroker.setJoinStyle(Qt::RoundJoin);
    hull_ = stroker.createStroke(outline).united(hull.size() > 2 ? outline : QPainterPath()).simplified();
}

void PalmItem::paint(QPainter& painter, const CanvasState& state) const
{
    if (hull_.isEmpty()) {
        return;
    }
    const ViewTransform& v = state.view;
    const double s = v.scale / 1000.0; // px per mm
    const QTransform toPx(s, 0.0, 0.0, -s, v.origin.x(), v.origin.y());
    painter.setPen(QPen(state.palette.palmStroke, 1.4));
    painter.setBrush(state.palette.palmFill);
    painter.drawPath(toPx.map(hull_));
    painter.setBrush(Qt::NoBrush);
}

void PalmItem::paintBaseFrame(QPainter& painter, const CanvasState& state) const
{
    const CanvasPalette& p = state.palette;
    const QPointF o = state.view.toPx(Eigen::Vector2d::Zero());
    constexpr double length = 26.0;
    painter.setPen(QPen(p.frameX.darker(115), 1.4));
    painter.drawLine(o, o + QPointF(length, 0.0));
    painter.setPen(QPen(p.frameY.darker(115), 1.4));
    painter.drawLine(o, o + QPointF(0.0, -length));
    painter.setPen(p.text);
    if (const QRectF box(o.x() + 4.0, o.y() + 2.0, 30.0, 16.0); isDrawable(box)) {
        painter.drawText(box, Qt::AlignLeft | Qt::AlignTop, QStringLiteral("b"));
    }
    painter.setPen(QPen(p.text, 1.2));
    painter.drawEllipse(o, 2.5, 2.5);
}

} // namespace prehensile::widgets
