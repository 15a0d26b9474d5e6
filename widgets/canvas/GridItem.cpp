#include "canvas/GridItem.h"

#include "document/Units.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <vector>

namespace prehensile::widgets {

double GridItem::niceAtLeast(double x)
{
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    for (const double m : {1.0, 2.0, 5.0}) {
        if (m * decade >= x) {
            return m * decade;
        }
    }
    return 10.0 * decade;
}

double GridItem::niceAtMost(double x)
{
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    for (const double m : {10.0, 5.0, 2.0}) {
        if (m * decade <= x) {
            return m * decade;
        }
    }
    return decade;
}

double GridItem::niceStepMm(const ViewTransform& view, double minPx)
{
    const double pxPerMm = view.scale / mmPerMetre;
    return niceAtLeast(minPx / pxPerMm);
}

namespace {

/// The multiples of `step` in [lo, hi], counted by an integer so that the loop ends: far from
/// the origin (a view at 1e15 m) x += step no longer changes x. None when there would be more
/// than `cap` of them or when neighbouring multiples are no longer apart in double precision.
std::vector<double> gridValues(double lo, double hi, double step, int cap)
{
    std::vector<double> out;
    const double first = std::ceil(lo / step);
    const double last = std::floor(hi / step);
    if (!std::isfinite(first) || !std::isfinite(last) || !(last - first < cap) ||
        std::max(std::abs(first), std::abs(last)) > 1e15) {
        return out;
    }
    for (double k = first; k <= last; k += 1.0) {
        out.push_back(k * step);
    }
    return out;
}

} // namespace

void GridItem::paint(QPainter& painter, const CanvasState& state, const QRectF& viewport) const
{
    const ViewTransform& v = state.view;
    const CanvasPalette& p = state.palette;
    const double minor = niceStepMm(v, 12.0);
    const double major = niceStepMm(v, 80.0);
    const Eigen::Vector2d lo = v.toModel(viewport.bottomLeft());
    const Eigen::Vector2d hi = v.toModel(viewport.topRight());
    painter.setRenderHint(QPainter::Antialiasing, false);
    // Lines are at least 12 px apart: a viewport holds this many of them.
    const int cap = static_cast<int>(std::max(viewport.width(), viewport.height()) / 12.0) + 2;
    auto lines = [&](double stepMm, const QColor& colour) {
        painter.setPen(QPen(colour, 1.0));
        const double step = fromMm(stepMm);
        for (const double x : gridValues(lo.x(), hi.x(), step, cap)) {
            const double px = std::round(v.toPx({x, 0.0}).x()) + 0.5;
            painter.drawLine(QPointF(px, viewport.top()), QPointF(px, viewport.bottom()));
        }
        for (const double y : gridValues(lo.y(), hi.y(), step, cap)) {
            const double py = std::round(v.toPx({0.0, y}).y()) + 0.5;
            painter.drawLine(QPointF(viewport.left(), py), QPointF(viewport.right(), py));
        }
    };
    lines(minor, p.gridMinor);
    lines(major, p.gridMajor);
    // The base frame's axes.
    painter.setPen(QPen(p.axis, 1.0));
    const QPointF o = v.toPx(Eigen::Vector2d::Zero());
    painter.drawLine(QPointF(std::round(o.x()) + 0.5, viewport.top()),
                     QPointF(std::round(o.x()) + 0.5, viewport.bottom()));
    painter.drawLine(QPointF(viewport.left(), std::round(o.y()) + 0.5),
                     QPointF(viewport.right(), std::round(o.y()) + 0.5));
    painter.setRenderHint(QPainter::Antialiasing, true);

    // Labels of the major lines along the top and left edges, in mm.
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 0.85);
    painter.setFont(font);
    painter.setPen(p.text);
    const double step = fromMm(major);
    for (const double x : gridValues(lo.x(), hi.x(), step, cap)) {
        const double px = v.toPx({x, 0.0}).x();
        if (px < viewport.left() + 34.0) {
            continue; // keep the corner for the y labels
        }
        painter.drawText(QRectF(px + 3.0, viewport.top() + 2.0, 60.0, 14.0), Qt::AlignLeft | Qt::AlignTop,
                         QString::number(std::round(toMm(x) * 1000.0) / 1000.0));
    }
    for (const double y : gridValues(lo.y(), hi.y(), step, cap)) {
        const double py = v.toPx({0.0, y}).y();
        if (py < viewport.top() + 30.0) {
            continue;
        }
        painter.drawText(QRectF(viewport.left() + 3.0, py - 15.0, 60.0, 14.0), Qt::AlignLeft | Qt::AlignBottom,
                         QString::number(std::round(toMm(y) * 1000.0) / 1000.0));
    }
}

void GridItem::paintScaleBar(QPainter& painter, const CanvasState& state, const QRectF& viewport,
                             double metresPerNewton) const
{
    const ViewTransform& v = state.view;
    const CanvasPalette& p = state.palette;
    const double mm = niceStepMm(v, 90.0);
    const double length = v.toPxLength(fromMm(mm));
    const QPointF a(viewport.left() + 16.0, viewport.bottom() - 18.0);
    const QPointF b = a + QPointF(length, 0.0);
    QColor plate = p.background;
    plate.setAlpha(215);
    const QFontMetricsF fm(painter.font());
    const QString forceText =
        metresPerNewton > 0.0
            ? QCoreApplication::translate("GridItem", "force arrows: 1 N = %1 mm").arg(toMm(metresPerNewton), 0, 'g', 3)
            : QString();
    const double textWidth = std::max(fm.horizontalAdvance(forceText), 0.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(plate);
    painter.drawRoundedRect(QRectF(a.x() - 8.0, a.y() - 24.0, length + textWidth + 40.0, 36.0), 4.0, 4.0);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(p.text, 1.5));
    painter.drawLine(a, b);
    painter.drawLine(a + QPointF(0.0, -5.0), a + QPointF(0.0, 3.0));
    painter.drawLine(b + QPointF(0.0, -5.0), b + QPointF(0.0, 3.0));
    painter.drawText(QRectF(a.x(), a.y() - 22.0, length, 16.0), Qt::AlignCenter,
                     QStringLiteral("%1 mm").arg(mm, 0, 'g', 6));
    if (!forceText.isEmpty()) {
        painter.setPen(p.force);
        painter.drawText(QRectF(b.x() + 18.0, a.y() - 16.0, textWidth + 4.0, 20.0), Qt::AlignLeft | Qt::AlignVCenter,
                         forceText);
    }
}

} // namespace prehensile::widgets
