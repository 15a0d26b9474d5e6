#include "design/DesignPoint.h"

#include "collision/CloseHand.h"
#include "geometry/ContactGeometry.h"
#include "model/PartPath.h"
#include "model/Validation.h"

#include <algorithm>
#include <string_view>

namespace prehensile {

DesignWorkspace::DesignWorkspace(const Grasp& grasp, const std::vector<std::string>& paths)
    : grasp_(grasp), paths_(paths)
{
    parameters_.reserve(paths.size());
    for (const std::string& path : paths) {
        parameters_.push_back(resolveParameter(grasp_, path));
    }
    for (const ParameterResolution& r : parameters_) {
        if (r.ok()) {
            r.ref.stopFollowing();
        }
    }
}

void DesignWorkspace::boundForces(std::span<const std::pair<double, double>> bounds)
{
    constexpr std::string_view normalForce = ".normal_force";
    balance_.forceBounds.clear();
    for (std::size_t k = 0; k < std::min(bounds.size(), paths_.size()); ++k) {
        const std::string_view path = paths_[k];
        if (!parameters_[k].ok() || !path.ends_with(normalForce)) {
            continue;
        }
        const std::optional<PartAddress> part = parsePartPath(path.substr(0, path.size() - normalForce.size()));
        if (part && part->kind == PartAddress::Kind::Contact) {
            balance_.forceBounds.push_back(
                {{part->finger, part->joint, part->contact}, bounds[k].first, bounds[k].second});
        }
    }
}

bool DesignWorkspace::outlineParameter() const
{
    return std::any_of(parameters_.begin(), parameters_.end(), [](const ParameterResolution& r) { return r.outline; });
}

const Grasp* DesignWorkspace::apply(std::span<const double> values, const DesignSteps& steps,
                                    std::optional<Grasp>& moved, std::string* why, bool* invalidValue)
{
    if (invalidValue != nullptr) {
        *invalidValue = false;
    }
    const auto fail = [why](std::string reason) -> const Grasp* {
        if (why != nullptr) {
            *why = std::move(reason);
        }
        return nullptr;
    };
    const std::size_t n = std::min(values.size(), parameters_.size());
    for (std::size_t k = 0; k < n; ++k) {
        parameters_[k].ref.set(values[k]);
    }
    const bool outline = outlineParameter();
    if (outline) {
        if (std::vector<GraspProblem> errors = validateObjectShape(grasp_.objectShape); !errors.empty()) {
            if (invalidValue != nullptr) {
                *invalidValue = true;
            }
            // The message starts with the field's path.
            return fail("the object outline is not valid there: " + errors.front().message);
        }
    }
    if (steps.followOutline || outline) {
        deriveContactGeometry(grasp_);
    }
    moved.reset();
    const Grasp* g = &grasp_;
    if (steps.reclose) {
        CloseHandResult closed = keepFingersClosed(*g);
        if (!closed.ok()) {
            return fail(closed.problems.empty() ? std::string("the hand does not close on the object")
                                                : "the hand does not close: " + closed.problems.front());
        }
        moved = std::move(closed.grasp);
        g = &*moved;
    }
    if (steps.rebalance) {
        ForceBalance balanced = balanceForces(*g, balance_);
        if (!balanced.balanced || !balanced.grasp) {
            return fail("the forces do not balance: " + balanced.error);
        }
        std::optional<Grasp> next = std::move(balanced.grasp);
        moved = std::move(next);
        g = &*moved;
    }
    return g;
}

std::vector<std::string> designParameterPaths(const Grasp& grasp)
{
    std::vector<std::string> paths;
    // A rigid axis of S_p has no stiffness to set: not a parameter.
    const auto contactFields = [&paths](const std::string& path, const Contact& c) {
        for (const char* field : {"kappa_o", "kappa_f", "normal_force"}) {
            paths.push_back(path + "." + field);
        }
        const char* axes[3] = {"surface_stiffness.x", "surface_stiffness.y", "surface_stiffness.zeta"};
        for (std::size_t axis = 0; axis < 3; ++axis) {
            if (!c.rigid[axis]) {
                paths.push_back(path + "." + axes[axis]);
            }
        }
        for (const char* field : {"friction", "position", "surface_offset", "normal_tilt"}) {
            paths.push_back(path + "." + field);
        }
    };
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        const Finger& finger = grasp.fingers[f];
        const std::string fp = "fingers[" + std::to_string(f) + "]";
        for (const char* field : {"base.x", "base.y", "base.theta"}) {
            paths.push_back(fp + "." + field);
        }
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            contactFields(fp + ".contacts[" + std::to_string(k) + "]", finger.baseContacts[k]);
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const std::string jp = fp + ".joints[" + std::to_string(j) + "]";
            for (const char* field : {"stiffness", "q0", "length"}) {
                paths.push_back(jp + "." + field);
            }
            for (std::size_t k = 0; k < finger.joints[j].link.contacts.size(); ++k) {
                contactFields(jp + ".contacts[" + std::to_string(k) + "]", finger.joints[j].link.contacts[k]);
            }
        }
    }
    for (const char* field : {"object.pose.x", "object.pose.y", "object.pose.theta"}) {
        paths.emplace_back(field);
    }
    for (const std::string& p : outlineParameterPaths(grasp.objectShape.kind)) {
        paths.push_back(p);
    }
    return paths;
}

std::vector<std::string> outlineParameterPaths(OutlineKind kind)
{
    std::vector<std::string> paths;
    switch (kind) {
    case OutlineKind::None:
        return paths;
    case OutlineKind::Circle:
    case OutlineKind::RoundedPolygon: // its corner radius
        paths.emplace_back("object.outline.radius");
        break;
    case OutlineKind::Ellipse:
        paths.emplace_back("object.outline.semi_axis_x");
        paths.emplace_back("object.outline.semi_axis_y");
        break;
    case OutlineKind::Stadium:
        paths.emplace_back("object.outline.radius");
        paths.emplace_back("object.outline.length");
        break;
    case OutlineKind::Path: // its segments are no single number: only its placement
        break;
    }
    for (const char* p :
         {"object.outline.placement.x", "object.outline.placement.y", "object.outline.placement.theta"}) {
        paths.emplace_back(p);
    }
    return paths;
}

std::string checkDesignParameters(const Grasp& grasp, const std::vector<std::string>& paths, const DesignSteps& steps)
{
    const DesignWorkspace probe(grasp, paths);
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const ParameterResolution& r = probe.parameters()[k];
        if (!r.ok()) {
            return r.error;
        }
        for (std::size_t m = 0; m < k; ++m) {
            if (paths[m] == paths[k]) {
                return paths[k] + ": given twice";
            }
        }
        if (r.outline && grasp.objectShape.kind == OutlineKind::None) {
            return paths[k] + ": the object has no outline";
        }
        if (r.outline) {
            const std::vector<std::string> own = outlineParameterPaths(grasp.objectShape.kind);
            if (std::find(own.begin(), own.end(), paths[k]) == own.end()) {
                std::string names;
                for (const std::string& p : own) {
                    names += (names.empty() ? "" : ", ") + p.substr(std::string("object.outline.").size());
                }
                return paths[k] + ": the outline has no such value (its values: " + names + ")";
            }
        }
    }
    if (steps.reclose && grasp.objectShape.kind == OutlineKind::None) {
        return "reclose: the object has no outline to close the hand on";
    }
    return {};
}

} // namespace prehensile
