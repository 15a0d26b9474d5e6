#include "quality/GraspHints.h"

#include "geometry/PlacedContacts.h"
#include "geometry/Transform2.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/SensitivityRanking.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace prehensile {

namespace {

/// The centre of a turn, as a fraction of the object's size, within which two centres are the
/// same point: the hints write lengths to 1e-3 of the size.
constexpr double sameCentre = 1e-3;

/// A displacement whose centre of rotation lies beyond this many sizes is a slide (as
/// describeDisplacement has it).
constexpr double slideBeyond = 1000.0;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// A length in mm, rounded to `resolution` (m): no more decimals than it resolves, trailing zeros
/// dropped, and never "-0".
std::string millimetres(double metres, double resolution)
{
    const double mm = metres * 1e3;
    const double res = std::max(resolution * 1e3, tolerances::resolutionFloorMm);
    if (std::abs(mm) < 0.5 * res) {
        return "0";
    }
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(res))), 0, 6);
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, mm);
    std::string s = text;
    if (s.find('.') != std::string::npos) {
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') {
            s.pop_back();
        }
    }
    return s == "-0" ? "0" : s;
}

std::string twoDigits(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.2g", v);
    return text;
}

/// The point of the object frame a displacement turns about, when it turns (not a slide).
std::optional<Eigen::Vector2d> turnCentre(const Eigen::Vector3d& eps, double size)
{
    const Eigen::Vector2d v = eps.head<2>();
    const double turn = eps.z();
    if (turn == 0.0 || std::abs(turn) * slideBeyond * size < v.norm()) {
        return std::nullopt;
    }
    // v + zeta Omega c = 0: the centre c = (-v_y, v_x) / zeta
    return Eigen::Vector2d(-v.y() / turn, v.x() / turn);
}

/// The index of the eigenvector of the analysis that turns the object about `point` and that
/// nothing resists (its eigenvalue zero within the verdict's tolerance, or negative), else -1.
int freeTurnAbout(const Analysis& a, const Eigen::Vector2d& point, double size)
{
    const int allowed = 3 - a.immobilised;
    if (allowed <= 0) {
        return -1;
    }
    const double zero = VerdictTolerances{}.relativeEigenvalue * a.eigenvalues.head(allowed).cwiseAbs().maxCoeff();
    for (int p = 0; p < allowed; ++p) {
        const std::optional<Eigen::Vector2d> c = turnCentre(a.eigenvectors.col(p), size);
        if (a.eigenvalues(p) <= zero && c && (*c - point).norm() <= sameCentre * size) {
            return p;
        }
    }
    return -1;
}

const char* frictionFix(HintReader reader)
{
    if (reader == HintReader::Editor) {
        return "Friction fixes it: make contacts rolling or sticking with a friction μ above 0 (a contact's "
               "Contact model and Friction μ).";
    }
    return "Friction fixes it: make contacts rolling or sticking with a friction above 0 (a contact's "
           "contact_model and friction in the project file).";
}

GraspHint balanceHint(const Grasp& grasp, HintReader reader)
{
    GraspHint h;
    h.kind = HintKind::Balance;
    const std::string what = grasp.load.any() ? " finds contact forces that carry the load."
                                              : " finds contact forces "
                                                "that balance.";
    switch (reader) {
    case HintReader::Editor:
        h.text = "Balance Forces (Ctrl+B)" + what;
        h.brief = "Balance Forces: Ctrl+B";
        break;
    case HintReader::CommandLine:
        h.text = "prehensile-cli balance FILE -o OUT" + what;
        h.brief = "prehensile-cli balance";
        break;
    case HintReader::Python:
        h.text = "prehensile.balance(grasp)" + what;
        h.brief = "prehensile.balance(grasp)";
        break;
    }
    return h;
}

GraspHint concurrencyHint(const Analysis& a, const NormalConcurrency& nc, int mode, double size, HintReader reader)
{
    GraspHint h;
    h.kind = HintKind::ConcurrentNormals;
    h.point = nc.point;
    const std::string where = nc.circleCentre
                                  ? "the circle's centre"
                                  : "(" + millimetres(nc.point.x(), sameCentre * size) + ", " +
                                        millimetres(nc.point.y(), sameCentre * size) + ") mm of the object frame";
    const std::string about = nc.circleCentre ? "it" : "that point";
    h.text = "Every contact slides and every normal passes through " + where +
             ": the contact forces have no moment about " + about + ", so nothing resists turning the object about " +
             about;
    if (mode >= 0) {
        h.mode = a.eigenvectors.col(mode);
        h.text += a.eigenvalues(mode) < 0.0 && a.verdict == Verdict::Unstable ? " (the object escapes that way)."
                                                                              : " (the free mode).";
    } else {
        h.text += nc.circleCentre ? ": turning a circle about its centre moves no contact." : ".";
        // The turn about the centre, unit (m, m, rad): origin moves by zeta Omega (0 - c).
        const Eigen::Vector3d turn(nc.point.y(), -nc.point.x(), 1.0);
        h.mode = turn.normalized();
    }
    h.text += std::string(" ") + frictionFix(reader);
    if (!nc.circleCentre) {
        h.text += " So does a contact whose normal misses that point.";
    }
    h.brief = "turns freely about " + (nc.circleCentre ? std::string("the circle's centre") : where) +
              ": make contacts roll or stick";
    return h;
}

const char* rankedWhere(HintReader reader)
{
    switch (reader) {
    case HintReader::Editor:
        return "the Sensitivities table ranks them all";
    case HintReader::CommandLine:
        return "analyze lists every sensitivity";
    case HintReader::Python:
        break;
    }
    return "Analysis.sensitivities holds them all";
}

/// The MoveParameter hint of one ranked sensitivity; `first` says whether it tops the whole ranking
/// (else it tops the hand's own parameters, after an object curvature).
std::optional<GraspHint> parameterHint(const Grasp& grasp, const Analysis& a, const RankedSensitivity& ranked,
                                       bool first, double size, HintReader reader)
{
    const Sensitivity& s = a.sensitivities[static_cast<std::size_t>(ranked.index)];
    const double slope = s.eigenvalueDerivatives(0);
    if (!std::isfinite(ranked.relative) || ranked.relative == 0.0 || slope == 0.0 || !std::isfinite(slope)) {
        return std::nullopt;
    }
    GraspHint h;
    h.kind = HintKind::MoveParameter;
    h.parameter = parameterPath(s);
    h.value = ranked.value;
    h.direction = slope > 0.0 ? 1 : -1;
    h.relative = ranked.relative;
    h.mode = a.eigenvectors.col(0);
    h.point = turnCentre(h.mode, size);
    const std::string label = parameterLabel(s, grasp);
    const std::string verb = h.direction > 0 ? "raise" : "lower";
    const std::string rate = " (now " + formatRounded(ranked.value) + " " + parameterUnit(s, grasp) +
                             "; a 1 % change moves λ_1 by " + twoDigits(std::abs(ranked.relative)) + " %): " + verb +
                             " it to raise λ_1";
    if (first) {
        h.text = "λ_1 < 0: the object escapes " + displacementWords(h.mode, size) +
                 ". The parameter that moves λ_1 most for its size is " + label +
                 (s.kind == ParameterKind::KappaObject ? ", the object's curvature" : "") + rate + " (" +
                 rankedWhere(reader) + ").";
    } else {
        h.text = "Of the hand's own parameters, " + label + " moves λ_1 most" + rate + ".";
    }
    h.brief = first ? verb + " " + label + " to raise λ_1" : "or, of the hand's own, " + verb + " " + label;
    return h;
}

/// The top of the ranking and, when that is an object's curvature (the object's shape, seldom the
/// designer's to change), the top of the hand's own parameters too.
std::vector<GraspHint> parameterHints(const Grasp& grasp, const Analysis& a, double size, HintReader reader)
{
    std::vector<GraspHint> out;
    std::vector<RankedSensitivity> ranked;
    try {
        ranked = rankSensitivities(a, grasp);
    } catch (const std::out_of_range&) {
        return out; // an analysis of another grasp: its sensitivities name parts this one lacks
    }
    if (ranked.empty()) {
        return out;
    }
    std::optional<GraspHint> top = parameterHint(grasp, a, ranked.front(), true, size, reader);
    if (!top) {
        return out;
    }
    out.push_back(std::move(*top));
    if (a.sensitivities[static_cast<std::size_t>(ranked.front().index)].kind != ParameterKind::KappaObject) {
        return out;
    }
    for (const RankedSensitivity& r : ranked) {
        if (a.sensitivities[static_cast<std::size_t>(r.index)].kind != ParameterKind::KappaObject) {
            if (std::optional<GraspHint> hand = parameterHint(grasp, a, r, false, size, reader)) {
                out.push_back(std::move(*hand));
            }
            break;
        }
    }
    return out;
}

GraspHint freeModeHint(const Analysis& a, double size)
{
    GraspHint h;
    h.kind = HintKind::FreeMode;
    h.mode = a.eigenvectors.col(0);
    h.point = turnCentre(h.mode, size);
    const std::string words = displacementWords(h.mode, size);
    h.text = "λ_1 is zero within tolerance: nothing resists " + words + " (the free mode). " +
             (h.point ? "A contact whose normal misses that point, or friction at a contact (rolling or sticking), "
                        "resists it."
                      : "A contact whose normal has a component along it, or friction at a contact (rolling or "
                        "sticking), resists it.");
    h.brief = "free: " + words;
    return h;
}

} // namespace

NormalConcurrency normalConcurrency(const Grasp& grasp)
{
    NormalConcurrency out;
    const std::vector<PlacedContact> placed = placedContacts(grasp);
    if (placed.size() < 2) {
        return out;
    }
    for (const PlacedContact& pc : placed) {
        if (pc.contact->model != ContactModel::Sliding) {
            return out;
        }
    }
    out.allSliding = true;
    // Contact points and normals in the object frame, where the eigenvectors of H^fs live.
    const Transform2 toObject = rigidInverse(fromPose(grasp.objectPose));
    const Eigen::Matrix2d r = toObject.topLeftCorner<2, 2>();
    const Eigen::Vector2d t = toObject.topRightCorner<2, 1>();
    std::vector<Eigen::Vector2d> points;
    std::vector<Eigen::Vector2d> normals;
    double size = 0.0;
    for (const PlacedContact& pc : placed) {
        points.push_back(r * pc.point() + t);
        normals.push_back((r * pc.normal()).normalized());
        size = std::max(size, points.back().norm());
    }
    const double relative = VerdictTolerances{}.relativeWrench;
    out.tolerance = relative * std::max(size, tolerances::leverFloor);
    // Parallel: every normal within `relative` (a sine) of the first one's line, so the forces'
    // component across it is below what the equilibrium test calls zero.
    bool parallel = true;
    for (const Eigen::Vector2d& n : normals) {
        parallel = parallel && std::abs(cross(normals.front(), n)) <= relative;
    }
    if (parallel) {
        out.parallel = true;
        out.freeDirection = Eigen::Vector2d(-normals.front().y(), normals.front().x());
        return out;
    }
    // The point nearest every line in the least-squares sense: sum (I - n n^T) (P - p_i) = 0.
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - normals[i] * normals[i].transpose();
        a += across;
        b += across * points[i];
    }
    out.point = a.ldlt().solve(b);
    const auto largestMiss = [&](const Eigen::Vector2d& p) {
        double miss = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            miss = std::max(miss, std::abs(cross(normals[i], p - points[i])));
        }
        return miss;
    };
    out.largestMiss = largestMiss(out.point);
    out.concurrent = out.largestMiss <= out.tolerance;
    if (out.concurrent && grasp.objectShape.kind == OutlineKind::Circle) {
        const Eigen::Vector2d centre(grasp.objectShape.placement.x, grasp.objectShape.placement.y);
        out.circleCentre = largestMiss(centre) <= out.tolerance;
        if (out.circleCentre) {
            out.point = centre;
        }
    }
    return out;
}

const char* hintKindName(HintKind kind)
{
    switch (kind) {
    case HintKind::ConcurrentNormals:
        return "concurrent-normals";
    case HintKind::MoveParameter:
        return "move-parameter";
    case HintKind::FreeMode:
        return "free-mode";
    case HintKind::Balance:
        break;
    }
    return "balance";
}

std::string displacementWords(const Eigen::Vector3d& eps, double size)
{
    if (const std::optional<Eigen::Vector2d> c = turnCentre(eps, size)) {
        if (c->norm() <= sameCentre * size) {
            return "turning about the object origin";
        }
        return "turning about (" + millimetres(c->x(), sameCentre * size) + ", " +
               millimetres(c->y(), sameCentre * size) + ") mm of the object frame";
    }
    const Eigen::Vector2d v = eps.head<2>();
    if (v.norm() == 0.0) {
        return "no displacement";
    }
    const Eigen::Vector2d u = v / v.norm();
    // Mostly along an axis: within 25 degrees of it (cos 25 deg = 0.906).
    if (std::abs(u.x()) >= 0.9) {
        return "sliding mostly along the object's x axis";
    }
    if (std::abs(u.y()) >= 0.9) {
        return "sliding mostly along the object's y axis";
    }
    char text[96];
    std::snprintf(text, sizeof text, "sliding along (%.2f, %.2f) of the object frame", u.x(), u.y());
    return text;
}

std::vector<GraspHint> graspHints(const Grasp& grasp, const Analysis& a, HintReader reader)
{
    std::vector<GraspHint> out;
    if (!a.valid() || a.fingers.size() != grasp.fingers.size()) {
        return out;
    }
    const double size = std::max(objectSize(grasp), tolerances::lengthScaleFloor);
    const bool unbalanced = a.verdict == Verdict::NotInEquilibrium && !a.inEquilibrium;
    const bool weak = a.verdict == Verdict::Marginal || a.verdict == Verdict::Unstable;
    if (unbalanced) {
        out.push_back(balanceHint(grasp, reader));
    }
    bool freeModeNamed = false;
    if (unbalanced || weak) {
        const NormalConcurrency nc = normalConcurrency(grasp);
        if (nc.concurrent) {
            const int mode = weak ? freeTurnAbout(a, nc.point, size) : -1;
            // A circle's centre is free whatever the forces; any other point when the analysis
            // finds that turn unresisted.
            if (mode >= 0 || (unbalanced && nc.circleCentre)) {
                out.push_back(concurrencyHint(a, nc, mode, size, reader));
                freeModeNamed = mode == 0;
            }
        }
    }
    if (a.verdict == Verdict::Unstable && a.eigenvalues(0) < 0.0) {
        for (GraspHint& h : parameterHints(grasp, a, size, reader)) {
            out.push_back(std::move(h));
        }
    }
    if (a.verdict == Verdict::Marginal && !freeModeNamed && a.immobilised < 3) {
        out.push_back(freeModeHint(a, size));
    }
    return out;
}

} // namespace prehensile
