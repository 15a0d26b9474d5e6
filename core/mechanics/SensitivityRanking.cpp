#include "mechanics/SensitivityRanking.h"

#include "model/PartPath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace prehensile {

namespace {

const Contact& contactOf(const Sensitivity& s, const Grasp& grasp)
{
    const Finger& f = grasp.fingers.at(static_cast<std::size_t>(s.finger));
    const std::vector<Contact>& list =
        s.joint < 0 ? f.baseContacts : f.joints.at(static_cast<std::size_t>(s.joint)).link.contacts;
    return list.at(static_cast<std::size_t>(s.contact));
}

} // namespace

double parameterValue(const Sensitivity& s, const Grasp& grasp)
{
    if (s.kind == ParameterKind::SynergyStiffness) {
        return grasp.synergies.stiffness.at(static_cast<std::size_t>(s.index));
    }
    if (s.kind == ParameterKind::JointStiffness) {
        return grasp.fingers.at(static_cast<std::size_t>(s.finger))
            .joints.at(static_cast<std::size_t>(s.joint))
            .stiffness;
    }
    const Finger& f = grasp.fingers.at(static_cast<std::size_t>(s.finger));
    if (s.kind == ParameterKind::JointCoupling) {
        return f.jointStiffness.at(static_cast<std::size_t>(s.joint)).at(static_cast<std::size_t>(s.index));
    }
    if (s.kind == ParameterKind::TendonStiffness) {
        return f.tendons.at(static_cast<std::size_t>(s.index)).stiffness;
    }
    const Contact& c = contactOf(s, grasp);
    switch (s.kind) {
    case ParameterKind::KappaObject:
        return c.kappaObject;
    case ParameterKind::KappaFinger:
        return c.kappaFinger;
    case ParameterKind::SurfaceStiffnessX:
        return c.surfaceStiffness(0, 0);
    case ParameterKind::SurfaceStiffnessY:
        return c.surfaceStiffness(1, 1);
    case ParameterKind::SurfaceStiffnessZeta:
        return c.surfaceStiffness(2, 2);
    case ParameterKind::JointStiffness:
    case ParameterKind::JointCoupling:
    case ParameterKind::TendonStiffness:
    case ParameterKind::SynergyStiffness:
        break;
    }
    return 0.0;
}

std::vector<RankedSensitivity> rankSensitivities(const Analysis& analysis, const Grasp& grasp)
{
    // lambda_1 is +infinity where rigid surfaces immobilise the object in every direction: no relative rate
    const double lambda1 = analysis.valid() && std::isfinite(analysis.eigenvalues(0)) ? analysis.eigenvalues(0) : 0.0;
    std::vector<RankedSensitivity> ranked;
    ranked.reserve(analysis.sensitivities.size());
    for (std::size_t i = 0; i < analysis.sensitivities.size(); ++i) {
        const Sensitivity& s = analysis.sensitivities[i];
        RankedSensitivity r;
        r.index = static_cast<int>(i);
        r.value = parameterValue(s, grasp);
        r.relative =
            lambda1 != 0.0 ? r.value / lambda1 * s.eigenvalueDerivatives(0) : std::numeric_limits<double>::quiet_NaN();
        ranked.push_back(r);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [&](const RankedSensitivity& a, const RankedSensitivity& b) {
        const bool ea = std::isfinite(a.relative);
        const bool eb = std::isfinite(b.relative);
        if (ea != eb) {
            return ea;
        }
        if (ea) {
            return std::abs(a.relative) > std::abs(b.relative);
        }
        return std::abs(analysis.sensitivities[static_cast<std::size_t>(a.index)].eigenvalueDerivatives(0)) >
               std::abs(analysis.sensitivities[static_cast<std::size_t>(b.index)].eigenvalueDerivatives(0));
    });
    return ranked;
}

std::string parameterLabel(const Sensitivity& s, const Grasp& grasp)
{
    return parameterPathLabel(parameterPath(s), grasp);
}

namespace {

/// A contact's or the object's value in words ("kappa_o" -> "κ_o", "surface_stiffness.zeta" ->
/// "surface stiffness ζ"); empty for a key it does not know.
std::string valueWords(const std::vector<PathPart>& parts, std::size_t from)
{
    static constexpr std::pair<std::string_view, std::string_view> words[] = {
        {"kappa_o", "κ_o"},
        {"kappa_f", "κ_f"},
        {"position", "position"},
        {"surface_offset", "surface offset"},
        {"normal_tilt", "normal tilt"},
        {"normal_force", "normal force"},
        {"friction", "friction μ"},
        {"tangential_force", "tangential force"},
        {"q0", "q0"},
        {"offset_angle", "offset angle"},
        {"stiffness", "stiffness"},
        {"length", "length"},
        {"radius", "radius"},
        {"semi_axis_x", "semi-axis x"},
        {"semi_axis_y", "semi-axis y"},
        {"mass", "mass"},
        {"x", "x"},
        {"y", "y"},
        {"theta", "θ"},
        {"zeta", "ζ"},
        {"moment", "moment"},
        {"xy", "xy"},
        {"x_zeta", "xζ"},
        {"y_zeta", "yζ"},
        {"surface_stiffness", "surface stiffness"},
        {"centre_of_mass", "centre of mass"},
        {"external_wrench", "external"},
        {"placement", "placement"},
    };
    std::string out;
    for (std::size_t k = from; k < parts.size(); ++k) {
        if (parts[k].index) {
            return {};
        }
        std::string_view said;
        for (const auto& [key, word] : words) {
            if (parts[k].key == key) {
                said = word;
            }
        }
        if (said.empty()) {
            return {};
        }
        out += (out.empty() ? "" : " ") + std::string(said);
    }
    return out;
}

} // namespace

std::string parameterPathLabel(std::string_view path, const Grasp& grasp)
{
    std::vector<PathPart> parts;
    std::string error;
    const std::string asIs(path);
    if (!splitPath(path, parts, error) || parts.size() < 2) {
        return asIs;
    }
    const auto said = [&](std::string subject, std::size_t from) {
        const std::string value = valueWords(parts, from);
        return value.empty() ? asIs : subject + ": " + value;
    };
    if (parts[0].key == "object" && !parts[0].index) {
        if (parts[1].key == "outline" && !parts[1].index) {
            return parts.size() > 3 && parts[2].key == "placement" ? said("outline placement", 3) : said("outline", 2);
        }
        return said("object", parts[1].key == "pose" && !parts[1].index ? 2 : 1);
    }
    if (parts[0].key == "gravity" && !parts[0].index) {
        return said("gravity", 1);
    }
    if (parts[0].key != "fingers" || !parts[0].index || *parts[0].index >= grasp.fingers.size()) {
        return asIs;
    }
    const Finger& f = grasp.fingers[*parts[0].index];
    std::string finger = f.name.empty() ? "finger " + std::to_string(*parts[0].index + 1) : f.name;
    const PathPart& second = parts[1];
    const auto contactLabel = [&](const std::vector<Contact>& list, const std::string& where, std::size_t at) {
        if (at + 1 >= parts.size() || parts[at].key != "contacts" || !parts[at].index ||
            *parts[at].index >= list.size()) {
            return asIs;
        }
        std::string subject = finger + ", " + where;
        if (list.size() > 1) {
            subject += ", contact " + std::to_string(*parts[at].index + 1);
        }
        return said(subject, at + 1);
    };
    if (second.key == "base" && !second.index) {
        return said(finger + ", base", 2);
    }
    if (second.key == "contacts") {
        return contactLabel(f.baseContacts, "base", 1);
    }
    if (second.key != "joints" || !second.index || *second.index >= f.joints.size() || parts.size() < 3) {
        return asIs;
    }
    const std::size_t j = *second.index;
    if (parts[2].key == "contacts") {
        return contactLabel(f.joints[j].link.contacts, "link " + std::to_string(j + 1), 2);
    }
    // The link's length belongs to the link; q0, the offset angle and the stiffness to its joint.
    return said(finger + (parts[2].key == "length" ? ", link " : ", joint ") + std::to_string(j + 1), 2);
}

} // namespace prehensile
