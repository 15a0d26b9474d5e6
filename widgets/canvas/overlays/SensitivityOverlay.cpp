#include "canvas/overlays/SensitivityOverlay.h"

#include "canvas/PixelLimits.h"

#include "canvas/overlays/OverlayPainting.h"
#include "document/GraspDocument.h"
#include "geometry/Kinematics.h"
#include "mechanics/SensitivityRanking.h"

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
    case ParameterKind::JointCoupling:
        return "k";
    case ParameterKind::TendonStiffness:
        return "t";
    case ParameterKind::SynergyStiffness:
        return "z";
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
    case ParameterKind::JointCoupling:
    case ParameterKind::TendonStiffness:
    case ParameterKind::SynergyStiffness: // the hand's, drawn at no joint (finger -1)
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
        // Ranked across families by the unit-free (p / lambda_1) d lambda_1 / dp, as the table.
        const double e = a.eigenvalues(0) != 0.0 ? parameterValue(s, g) / a.eigenvalues(0) * s.eigenvalueDerivatives(0)
                                                 : s.eigenvalueDerivatives(0);
        arrow.rank = std::abs(e);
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
        std::partial_sort(arrows_.begin(), arrows_.begin() + maxArrows, arrows_.end(),
                          [](const Arrow& x, const Arrow& y) { return x.rank > y.rank; });
        arrows_.resize(maxArrows);
    }
    // The size of the grasp: arrows are drawn in proportion to it, so they shrink with it when the
    // view zooms out instead of dwarfing it (fixed pixel lengths did).
    Eigen::Vector2d lo = g.objectPose.x * Eigen::Vector2d::UnitX() + g.objectPose.y * Eigen::Vector2d::UnitY();
    Eigen::Vector2d hi = lo;
    for (const Arrow& arrow : arrows_) {
        lo = lo.cwiseMin(arrow.anchor);
        hi = hi.cwiseMax(arrow.anchor);
    }
    graspSize_ = std::max((hi - lo).norm(), 1e-3);
    for (Arrow& arrow : arrows_) {
        const int fam = static_cast<int>(familyOf(a.sensitivities[arrow.sensitivity].kind));
        arrow.translation = maxT[fam] > 0.0 ? Eigen::Vector2d(arrow.translation / maxT[fam]) : Eigen::Vector2d::Zero();
        arrow.rotation = maxR[fam] > 0.0 ? arrow.rotation / maxR[fam] : 0.0;
        arrow.relativeEffect = maxE[fam] > 0.0 ? std::abs(arrow.relativeEffect) / maxE[fam] : 0.0;
    }
}

double SensitivityOverlay::longestArrowPx(const CanvasState& state) const
{
    return std::clamp(state.view.toPxLength(maxArrowFraction * graspSize_), 8.0, maxArrowPx);
}

QPointF SensitivityOverlay::tipPx(const Arrow& a, const CanvasState& state) const
{
    const double n = a.translation.norm();
    const QPointF from = state.view.toPx(a.anchor);
    if (n < 1e-3) {
        return from;
    }
    const double longest = longestArrowPx(state);
    const double len = longest * (minArrowFraction + (1.0 - minArrowFraction) * n);
    const Eigen::Vector2d u = a.translation / n;
    return from + QPointF(u.x() * len, -u.y() * len);
}

std::vector<QRectF> SensitivityOverlay::labelBoxes(const CanvasState& state) const
{
    // Each letter beyond its arrow's tip, or turned round the tip (up to half a turn either way)
    // until it clears the letters placed before it; one that finds no free place is left out
    // (its arrow still shows its tooltip). Larger effects are placed first.
    constexpr double half = 7.0;
    std::vector<QRectF> placed;
    std::vector<QRectF> boxes(arrows_.size());
    std::vector<std::size_t> order(arrows_.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(),
                     [this](std::size_t x, std::size_t y) { return arrows_[x].rank > arrows_[y].rank; });
    for (const std::size_t i : order) {
        const QPointF from = state.view.toPx(arrows_[i].anchor);
        const QPointF tip = tipPx(arrows_[i], state);
        const QPointF d = tip - from;
        const double len = std::hypot(d.x(), d.y());
        const double base = len > 0.5 ? std::atan2(d.y(), d.x()) : -0.6;
        const QPointF centre = len > 0.5 ? tip : from;
        for (int k = 0; k < 9; ++k) {
            const double turn = (k % 2 == 1 ? 1.0 : -1.0) * ((k + 1) / 2) * std::numbers::pi / 8.0;
            const double angle = base + turn;
            const QPointF at = centre + QPointF(std::cos(angle), std::sin(angle)) * (half + 3.0);
            const QRectF box(at - QPointF(half, half), QSizeF(2 * half, 2 * half));
            if (std::none_of(placed.begin(), placed.end(), [&](const QRectF& r) { return r.intersects(box); })) {
                placed.push_back(box);
                boxes[i] = box;
                break;
            }
        }
    }
    return boxes;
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
    const double longest = longestArrowPx(state);
    const std::vector<QRectF> boxes = labelBoxes(state);
    std::size_t index = 0;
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
            const double radius = (familyOf(s.kind) == SensitivityFamily::JointStiffness ? 0.3 : 0.2) * longest;
            OverlayPainting::momentArc(painter, from, radius, -sweep / 2.0, sweep, colour,
                                       1.2 + 1.5 * arrow.relativeEffect);
        }
        painter.setPen(colour.darker(130));
        if (const QRectF& box = boxes[index]; !box.isNull() && isDrawable(box)) {
            painter.drawText(box, Qt::AlignCenter, QString::fromUtf8(familyLetter(s.kind)));
        }
        ++index;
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
