#include "canvas/overlays/WrenchOverlay.h"

#include "canvas/PixelLimits.h"

#include "canvas/overlays/OverlayPainting.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "mechanics/FirstOrderMotion.h"
#include "presentation/AnalysisFormat.h"

#include <Eigen/Geometry>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

double forceSum(const Grasp& g)
{
    double sum = 0.0;
    for (const Finger& f : g.fingers) {
        for (const Contact& c : f.baseContacts) {
            sum += std::abs(c.normalForce);
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                sum += std::abs(c.normalForce);
            }
        }
    }
    return sum;
}

} // namespace

WrenchOverlay::WrenchOverlay(GraspDocument* document, QObject* parent) : CanvasOverlay(parent), document_(document)
{
    connect(document_, &GraspDocument::analysisChanged, this, &CanvasOverlay::changed);
}

void WrenchOverlay::paint(QPainter& painter, const CanvasState& state) const
{
    const Analysis& a = document_->analysis();
    if (!a.valid() || a.inEquilibrium) {
        return;
    }
    const Grasp& g = document_->grasp();
    const double total = std::max(forceSum(g), 1e-12);
    // The net unbalanced wrench on the object, -G^fs (object frame): where the object would move.
    const Eigen::Vector3d w = -a.wrench;
    const Eigen::Vector2d force = Eigen::Rotation2Dd(g.objectPose.theta) * w.head<2>();
    const QPointF o = state.view.toPx(Eigen::Vector2d(g.objectPose.x, g.objectPose.y));
    const QColor colour(0xc2, 0x18, 0x5b);
    painter.save();
    const double fn = force.norm();
    QPointF labelAt = o + QPointF(14, 22);
    if (fn > 1e-9 * total) {
        // 30 px for a residual of 1 % of the forces, 130 px for 100 % and more (logarithmic).
        const double rel = std::clamp(std::log10(fn / total) + 2.0, 0.0, 2.0);
        const double len = 30.0 + 50.0 * rel;
        const Eigen::Vector2d u = force / fn;
        const QPointF tip = o + QPointF(u.x() * len, -u.y() * len);
        OverlayPainting::arrow(painter, o, tip, colour, 3.0, 12.0);
        labelAt = tip + QPointF(8, u.y() > 0 ? -8 : 16);
    }
    const double m = w.z();
    const double reach = std::max(0.01, state.view.toModelLength(100.0));
    if (std::abs(m) > 1e-9 * total * reach) {
        const double rel = std::clamp(std::log10(std::abs(m) / (total * reach)) + 2.0, 0.0, 2.0);
        const double sweep = (0.5 + 1.2 * rel) * (m > 0 ? 1.0 : -1.0);
        OverlayPainting::momentArc(painter, o, 26.0, std::numbers::pi / 2.0 - sweep / 2.0, sweep, colour, 2.5);
    }
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QString text = legend();
    const QFontMetricsF fm(font);
    QRectF box(labelAt, QSizeF(fm.horizontalAdvance(text) + 10, fm.height() + 4));
    // The legend whole on the canvas: moved left when it would run past the right edge.
    const double right = painter.viewport().width() - 4.0;
    if (box.right() > right) {
        box.moveRight(std::max(right, box.width() + 4.0));
    }
    QColor bg = state.palette.background;
    bg.setAlpha(220);
    painter.setPen(Qt::NoPen);
    painter.setBrush(bg);
    painter.drawRoundedRect(box, 3, 3);
    painter.setPen(colour);
    if (isDrawable(box)) {
        painter.drawText(box, Qt::AlignCenter, text);
    }
    painter.restore();
}

QString WrenchOverlay::legend() const
{
    const Analysis& a = document_->analysis();
    if (!a.valid() || a.inEquilibrium) {
        return {};
    }
    const Grasp& g = document_->grasp();
    const double force = AnalysisFormat::forceResolution(a, g);
    const double moment = force * std::max(objectSize(g), 1e-6) * mmPerMetre;
    const Eigen::Vector2d f = Eigen::Rotation2Dd(g.objectPose.theta) * Eigen::Vector2d(-a.wrench.head<2>());
    return QObject::tr("Unbalanced, the object is pushed: %1, %2 N   %3 N·mm  (−G^fs)")
        .arg(AnalysisFormat::measured(f.x(), force), AnalysisFormat::measured(f.y(), force),
             AnalysisFormat::measured(-a.wrench.z() * mmPerMetre, moment));
}

} // namespace prehensile::widgets
