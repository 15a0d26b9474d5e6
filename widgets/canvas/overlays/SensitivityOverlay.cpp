#include "canvas/overlays/SensitivityOverlay.h"

#include "canvas/PixelLimits.h"

#include "canvas/overlays/OverlayPainting.h"
#include "document/GraspDocument.h"
#include "geometry/Kinematics.h"

#include <Eigen/Geometry>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

const char* familyLetter(ParameterKind k)
{
    switch (k) {
    case ParameterKind::KappaObject:
        return "o";
    case ParameterKind::KappaFinger:
        return "f";
    case ParameterKind::JointStiffness:
        return "a";
    case ParameterKind::SurfaceStiffnessX:
        return "x";
    case ParameterKind::SurfaceStiffnessY:
        return "y";
    case ParameterKind::SurfaceStiffnessZeta:
        return "ζ";
    }
    return "";
}

} // namespace

SensitivityFamily familyOf(ParameterKind kind)
{
    switch (kind) {
    case ParameterKind::KappaObject:
        return SensitivityFamily::ObjectCurvature;
    case ParameterKind::KappaFinger:
        return SensitivityFamily::FingerCurvature;
    case ParameterKind::JointStiffness:
        return SensitivityFamily::JointStiffness;
    case ParameterKind::SurfaceStiffnessX:
    case ParameterKind::SurfaceStiffnessY:
    case ParameterKind::SurfaceStiffnessZeta:
        break;
    }
    return SensitivityFamily::SurfaceStiffness;
}

SensitivityOverlay::SensitivityOverlay(GraspDocument* document, QObject* parent)
    : CanvasOverlay(parent), document_(document)
{
    connect(document_, &GraspDocument::analysisChanged, this, [this] {
        rebuild();
        if (isShown()) {
            emit changed(); // hidden arrows need no repaint
        }
    });
    rebuild();
    // Off until asked for (the Sensitivities dock's Arrows box): at low zoom they crowd the grasp.
    setShown(false);
}

void SensitivityOverlay::setFamilyShown(SensitivityFamily family, bool shown)
{
    if (shownFamilies_[static_cast<int>(family)] == shown) {
        return;
    }
    shownFamilies_[static_cast<int>(family)] = shown;
    rebuild();
    emit changed();
}

void SensitivityOverlay::rebuild()
{
    arrows_.clear();
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        return;
    }
    const Grasp& g = document_->grasp();
    std::vector<FingerFrames> frames;
    for (const Finger& f : g.fingers) {
        frames.push_back(fingerFrames(f));
    }
    const Eigen::Rotation2Dd toBase(g.objectPose.theta);
    std::array<double, 4> maxT{};
    std::array<double, 4> maxR{};
    std::array<double, 4> maxE{};
    for (std::size_t i = 0; i < a.sensitivities.size(); ++i) {
        const Sensitivity& s = a.sensitivities[i];
        const int fam = static_cast<int>(familyOf(s.kind));
        if (!shownFamilies_[fam] || s.finger < 0 || s.finger >= static_cast<int>(frames.size())) {
            continue;
        }
        const FingerFrames& fr = frames[s.finger];
        Transform2 at;
        if (s.contact < 0) {
            if (s.joint < 0 || s.joint >= static_cast<int>(fr.joints.size())) {
                continue;
            }
            at = fr.joints[s.joint];
        } else if (s.joint < 0) {
            at = fr.baseContacts.at(s.contact);
        } else {
            at = fr.linkContacts.at(s.joint).at(s.contact);
        }
        Arrow arrow;
        arrow.sensitivity = static_cast<int>(i);
        arrow.anchor = at.topRightCorner<2, 1>();
        arrow.translation = toBase * s.direction.head<2>();
        arrow.rotation = s.direction.z();
        arrow.relativeEffect = s.eigenvalueDerivatives(0);
        maxT[fam] = std::max(maxT[fam], arrow.translation.norm());
        maxR[fam] = std::max(maxR[fam], std::abs(arrow.rotation));
        maxE[fam] = std::max(maxE[fam], std::abs(arrow.relativeEffect));
        arrows_.push_back(arrow);
    }
    // The arrows of the largest effects on lambda_1 only: beyond a few dozen the canvas is a
    // thicket nobody reads, and a grasp at the file limits has 7,200 of them (a repaint then took
    // most of a second). The table lists them all.
    constexpr std::size_t maxArrows = 48;
    if (arrows_.size() > maxArrows) {
        std::partial_sort(
            arrows_.begin(), arrows_.begin() + maxArrows, arrows_.end(),
            [](const Arrow& x, const Arrow& y) { return std::abs(x.relativeEffect) > std::abs(y.relativeEffect); });
        arrows_.resize(maxArrows);
    }
    for (Arrow& arrow : arrows_) {
        const int fam = static_cast<int>(familyOf(a.sensitivities[arrow.sensitivity].kind));
        arrow.translation = maxT[fam] > 0.0 ? Eigen::Vector2d(arrow.translation / maxT[fam]) : Eigen::Vector2d::Zero();
        arrow.rotation = maxR[fam] > 0.0 ? arrow.rotation / maxR[fam] : 0.0;
        arrow.relativeEffect = maxE[fam] > 0.0 ? std::abs(arrow.relativeEffect) / maxE[fam] : 0.0;
    }
}

QPointF SensitivityOverlay::tipPx(const Arrow& a, const CanvasState& state) const
{
    const double n = a.translation.norm();
    const QPointF from = state.view.toPx(a.anchor);
    if (n < 1e-3) {
        return from;
    }
    const double len = minArrowPx + (maxArrowPx - minArrowPx) * n;
    const Eigen::Vector2d u = a.translation / n;
    return from + QPointF(u.x() * len, -u.y() * len);
}

void SensitivityOverlay::paint(QPainter& painter, const CanvasState& state) const
{
    const Analysis& a = document_->analysis();
    if (!a.valid() || arrows_.empty()) {
        return;
    }
    painter.save();
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 0.85);
    font.setBold(true);
    painter.setFont(font);
    for (const Arrow& arrow : arrows_) {
        const Sensitivity& s = a.sensitivities[arrow.sensitivity];
        const double effect = s.eigenvalueDerivatives(0);
        const QColor colour = OverlayPainting::effectColour(effect, arrow.relativeEffect);
        const QPointF from = state.view.toPx(arrow.anchor);
        const QPointF tip = tipPx(arrow, state);
        if (tip != from) {
            OverlayPainting::arrow(painter, from, tip, colour, 1.5 + 2.0 * arrow.relativeEffect, 8.0);
        }
        if (std::abs(arrow.rotation) > 1e-3) {
            const double sweep = (0.4 + 1.6 * std::abs(arrow.rotation)) * (arrow.rotation > 0 ? 1.0 : -1.0);
            const double radius = familyOf(s.kind) == SensitivityFamily::JointStiffness ? 20.0 : 13.0;
            OverlayPainting::momentArc(painter, from, radius, -sweep / 2.0, sweep, colour,
                                       1.2 + 1.5 * arrow.relativeEffect);
        }
        painter.setPen(colour.darker(130));
        const QPointF label =
            tip == from ? from + QPointF(16, -10)
                        : tip + (tip - from) * (8.0 / std::max(1.0, std::hypot((tip - from).x(), (tip - from).y())));
        if (const QRectF box(label - QPointF(8, 8), QSizeF(16, 16)); isDrawable(box)) {
            painter.drawText(box, Qt::AlignCenter, QString::fromUtf8(familyLetter(s.kind)));
        }
    }
    painter.restore();
}

QString SensitivityOverlay::toolTipAt(const QPointF& px, const CanvasState& state) const
{
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        return {};
    }
    const Grasp& g = document_->grasp();
    QStringList lines;
    for (const Arrow& arrow : arrows_) {
        const QPointF from = state.view.toPx(arrow.anchor);
        const QPointF tip = tipPx(arrow, state);
        // distance from px to the segment from-tip
        const QPointF d = tip - from;
        const double len2 = d.x() * d.x() + d.y() * d.y();
        const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(px - from, d) / len2, 0.0, 1.0) : 0.0;
        const QPointF q = from + t * d - px;
        if (std::hypot(q.x(), q.y()) > 6.0) {
            continue;
        }
        const Sensitivity& s = a.sensitivities[arrow.sensitivity];
        const QString unit = QString::fromUtf8(parameterUnit(s, g));
        lines << QObject::tr("<b>%1</b><br>dλ₁/dp %2, dλ₂/dp %3, dλ₃/dp %4 (λ unit per %5)<br>b = (%6, %7, %8), c = %9")
                     .arg(QString::fromStdString(parameterPath(s)))
                     .arg(s.eigenvalueDerivatives(0), 0, 'g', 3)
                     .arg(s.eigenvalueDerivatives(1), 0, 'g', 3)
                     .arg(s.eigenvalueDerivatives(2), 0, 'g', 3)
                     .arg(unit)
                     .arg(s.direction.x(), 0, 'g', 3)
                     .arg(s.direction.y(), 0, 'g', 3)
                     .arg(s.direction.z(), 0, 'g', 3)
                     .arg(s.coefficient, 0, 'g', 3);
    }
    return lines.join(QStringLiteral("<br>"));
}

} // namespace prehensile::widgets
