// The rules of a link's profile and of where its contacts lie (model/LinkProfile.h).
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

void problem(std::vector<GraspProblem>& out, const std::string& path, const std::string& words)
{
    out.push_back({ProblemKind::InvalidValue, path, path + ": " + words});
}

bool finite(std::vector<GraspProblem>& out, const std::string& path, double value)
{
    if (!std::isfinite(value)) {
        problem(out, path, "expected a finite number, got " + formatNumber(value));
        return false;
    }
    return true;
}

/// The material's values checked as a contact's (S_p positive definite, friction in range, a
/// rolling or sticking model with friction), named at `path`.
void validateMaterial(std::vector<GraspProblem>& out, const SurfaceMaterial& m, const std::string& path)
{
    Contact c;
    c.surfaceStiffness = m.surfaceStiffness;
    c.rigid = m.rigid;
    c.friction = m.friction;
    c.model = m.model;
    c.normalForce = 1.0;
    c.kappaObject = 1.0;
    const std::string fake = "material";
    for (GraspProblem& p : validateContact(c, fake)) {
        if (p.kind == ProblemKind::InvalidValue) {
            const std::string field = p.path.substr(fake.size());
            problem(out, path + field, p.message.substr(p.path.size() + 2));
        }
    }
}

} // namespace

bool profileLooksValid(const Link& link)
{
    // validateProfile's rules without a message: the usual case (every drag) builds no string.
    const auto materialOk = [](const SurfaceMaterial& m) {
        return m == SurfaceMaterial{} ||
               (m.surfaceStiffness.allFinite() && std::isfinite(m.friction) && m.friction >= 0.0 &&
                (m.model == ContactModel::Sliding || m.friction > 0.0) &&
                (m.surfaceStiffness - m.surfaceStiffness.transpose()).isZero(0.0) && !m.rigid[0] && !m.rigid[1] &&
                !m.rigid[2] && m.surfaceStiffness.isDiagonal(0.0) && m.surfaceStiffness(0, 0) > 0.0 &&
                m.surfaceStiffness(1, 1) > 0.0 && m.surfaceStiffness(2, 2) > 0.0 &&
                m.friction <= maxFrictionCoefficient);
    };
    if (link.profile.size() > static_cast<std::size_t>(GraspLimits::maxSegmentsPerLink) || !materialOk(link.surface)) {
        return false;
    }
    for (const ProfileSegment& s : link.profile) {
        const bool finite = std::isfinite(s.position) && std::isfinite(s.surfaceOffset) &&
                            std::isfinite(s.normalTilt) && std::isfinite(s.kappaFinger) && std::isfinite(s.halfLength);
        if (!finite || s.surfaceOffset < 0.0 || !(s.halfLength > 0.0) ||
            std::abs(s.kappaFinger) * s.halfLength > 0.5 * std::numbers::pi * (1.0 + tolerances::rounding) ||
            (s.material && !materialOk(*s.material))) {
            return false;
        }
    }
    for (const Contact& c : link.contacts) {
        if (c.pinned()) {
            continue;
        }
        if (!std::isfinite(c.arc)) {
            return false;
        }
        if (c.on == ContactPlace::BoxFace) {
            if (c.arc < 0.0 || c.arc > link.length) {
                return false;
            }
        } else if (c.segment < 0 || static_cast<std::size_t>(c.segment) >= link.profile.size() ||
                   std::abs(c.arc) > link.profile[static_cast<std::size_t>(c.segment)].halfLength) {
            return false;
        }
    }
    return true;
}

bool profilePlain(const Link& link)
{
    if (!link.profile.empty() || !(link.surface == SurfaceMaterial{})) {
        return false;
    }
    for (const Contact& c : link.contacts) {
        if (!c.pinned()) {
            return false;
        }
    }
    return true;
}

std::vector<GraspProblem> validateProfile(const Link& link, const std::string& jointPath)
{
    std::vector<GraspProblem> out;
    validateMaterial(out, link.surface, jointPath + ".surface");
    const std::size_t count = link.profile.size();
    if (count > static_cast<std::size_t>(GraspLimits::maxSegmentsPerLink)) {
        problem(out, jointPath + ".profile",
                "at most " + std::to_string(GraspLimits::maxSegmentsPerLink) + " segments per link, got " +
                    std::to_string(count));
        return out;
    }
    for (std::size_t k = 0; k < count; ++k) {
        const ProfileSegment& s = link.profile[k];
        const std::string p = jointPath + ".profile[" + std::to_string(k) + "]";
        bool ok = finite(out, p + ".position", s.position);
        ok = finite(out, p + ".surface_offset", s.surfaceOffset) && ok;
        ok = finite(out, p + ".normal_tilt", s.normalTilt) && ok;
        ok = finite(out, p + ".kappa_f", s.kappaFinger) && ok;
        ok = finite(out, p + ".half_length", s.halfLength) && ok;
        if (!ok) {
            continue;
        }
        if (s.surfaceOffset < 0.0) {
            problem(out, p + ".surface_offset", "expected a number >= 0 m, got " + formatNumber(s.surfaceOffset));
        }
        if (!(s.halfLength > 0.0)) {
            problem(out, p + ".half_length",
                    "expected a positive arc length (m, on each side of the midpoint), got " +
                        formatNumber(s.halfLength));
        } else if (std::abs(s.kappaFinger) * s.halfLength > 0.5 * std::numbers::pi * (1.0 + tolerances::rounding)) {
            // A pad is at most a quarter turn each side (PadSurface); 1e-12: the quarter turn
            // pi / (2 |kappa_f|) itself, as the migration writes it, is allowed after its rounding.
            problem(out, p + ".half_length",
                    "an arc of kappa_f = " + formatNumber(s.kappaFinger) + " 1/m turns at most a quarter turn each " +
                        "side: expected at most " + formatRounded(0.5 * std::numbers::pi / std::abs(s.kappaFinger)) +
                        " m, got " + formatNumber(s.halfLength) + " m");
        }
        if (s.material) {
            validateMaterial(out, *s.material, p + ".material");
        }
    }
    for (std::size_t k = 0; k < link.contacts.size(); ++k) {
        const Contact& c = link.contacts[k];
        if (c.pinned()) {
            continue;
        }
        const std::string p = jointPath + ".contacts[" + std::to_string(k) + "]";
        if (!finite(out, p + ".s", c.arc)) {
            continue;
        }
        if (c.on == ContactPlace::BoxFace) {
            if (c.arc < 0.0 || c.arc > link.length) {
                problem(out, p + ".s",
                        "expected a distance from 0 to " + formatNumber(link.length) +
                            " m along the box face (the link's length), got " + formatNumber(c.arc) + " m");
            }
            continue;
        }
        if (c.segment < 0 || static_cast<std::size_t>(c.segment) >= count) {
            problem(out, p + ".segment",
                    count == 0 ? "the link has no profile segments, got segment " + std::to_string(c.segment)
                               : "expected a segment of the link's profile (0 to " + std::to_string(count - 1) +
                                     "), got " + std::to_string(c.segment));
            continue;
        }
        const double h = link.profile[static_cast<std::size_t>(c.segment)].halfLength;
        if (std::abs(c.arc) > h) {
            problem(out, p + ".s",
                    "expected an arc length from " + formatNumber(-h) + " to " + formatNumber(h) + " m along segment " +
                        std::to_string(c.segment) + " (its half length), got " + formatNumber(c.arc) + " m");
        }
    }
    return out;
}

} // namespace prehensile
