#include "io/AnalysisJson.h"

#include "geometry/PlacedContacts.h"
#include "io/HintsJson.h"
#include "model/Tolerances.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace prehensile {

namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    Json a = Json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        a.push_back(v(i));
    }
    return a;
}

Json rows(const Eigen::MatrixXd& m)
{
    Json a = Json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        a.push_back(vec(m.row(r).transpose()));
    }
    return a;
}

std::string fmt(double v, const char* spec = "%.6g")
{
    char buf[64];
    std::snprintf(buf, sizeof buf, spec, v);
    return buf;
}

std::string jointName(const Grasp& g, int finger, int joint)
{
    return g.fingers[static_cast<std::size_t>(finger)].joints[static_cast<std::size_t>(joint)].type ==
                   JointType::Revolute
               ? "Nm"
               : "N";
}

/// A margin for JSON: null when infinite (the linear model lets no contact go).
Json marginValue(double margin)
{
    return std::isfinite(margin) ? Json(margin) : Json(nullptr);
}

std::string contactOf(const LoadMargin& m, int c)
{
    if (c < 0) {
        return {};
    }
    const ContactRef& r = m.contacts[static_cast<std::size_t>(c)];
    return contactPath(r.finger, r.joint, r.contact);
}

Json directionJson(const LoadMargin& m, const MarginDirection& d)
{
    Json j;
    if (!std::isnan(d.angle)) {
        j["angle"] = d.angle;
    }
    j["margin"] = marginValue(d.margin);
    j["first_contact"] = d.firstContact < 0 ? Json(nullptr) : Json(contactOf(m, d.firstContact));
    if (d.slips) {
        j["slips"] = true; // a rolling or sticking contact reaches its friction cone's edge
    }
    return j;
}

std::string marginAmount(double margin, const char* unit)
{
    return std::isfinite(margin) ? fmt(margin) + " " + unit : std::string("unbounded");
}

Json loadJson(const Grasp& g, const Analysis& a)
{
    const ObjectLoad& l = g.load;
    return {{"mass", l.mass},
            {"centre_of_mass", {l.centreOfMass.x(), l.centreOfMass.y()}},
            {"gravity", {l.gravity.x(), l.gravity.y()}},
            {"external_wrench", {l.externalWrench.x(), l.externalWrench.y(), l.externalWrench.z()}},
            {"wrench", vec(a.loadWrench)}};
}

Json marginJson(const LoadMargin& m, bool withCurve = false)
{
    Json j;
    j["available"] = m.ok;
    if (!m.ok) {
        j["why"] = m.error;
        return j;
    }
    j["model"] = "linear";
    j["weakest_force"] = directionJson(m, m.weakest);
    j["moment_counter_clockwise"] = directionJson(m, m.counterClockwise);
    j["moment_clockwise"] = directionJson(m, m.clockwise);
    j["directions"] = m.forces.size();
    if (withCurve) {
        Json curve = Json::array();
        for (const MarginDirection& d : m.forces) {
            curve.push_back(directionJson(m, d));
        }
        j["curve"] = curve;
    }
    return j;
}

} // namespace

std::string marginToJson(const LoadMargin& m, int indent, bool withCurve)
{
    return marginJson(m, withCurve).dump(indent) + "\n";
}

std::string marginText(const LoadMargin& m)
{
    if (!m.ok) {
        return "load margin: none (" + m.error + ")";
    }
    std::string text = "load margin (linear model): weakest force " + marginAmount(m.weakest.margin, "N");
    if (std::isfinite(m.weakest.margin)) {
        text += " towards " + fmt(m.weakest.angle * 180.0 / std::numbers::pi, "%.0f") + " deg (base frame), " +
                contactOf(m, m.weakest.firstContact) + (m.weakest.slips ? " slips first" : " lets go first");
    }
    text += "; moments " + marginAmount(m.counterClockwise.margin, "Nm") + " counter-clockwise, " +
            marginAmount(m.clockwise.margin, "Nm") + " clockwise";
    return text;
}

std::string loadText(const Grasp& g, const Analysis& a)
{
    if (!g.load.any()) {
        return "load: none";
    }
    std::string text = "load: ";
    if (g.load.mass != 0.0) {
        text += fmt(g.load.mass * 1e3) + " g at (" + fmt(g.load.centreOfMass.x() * 1e3) + ", " +
                fmt(g.load.centreOfMass.y() * 1e3) + ") mm under gravity (" + fmt(g.load.gravity.x()) + ", " +
                fmt(g.load.gravity.y()) + ") m/s^2";
    }
    if (g.load.externalWrench != Eigen::Vector3d::Zero()) {
        text += std::string(g.load.mass != 0.0 ? "; " : "") + "external wrench (" + fmt(g.load.externalWrench.x()) +
                " N, " + fmt(g.load.externalWrench.y()) + " N, " + fmt(g.load.externalWrench.z()) + " Nm)";
    }
    return text + "; total (" + fmt(a.loadWrench.x()) + " N, " + fmt(a.loadWrench.y()) + " N, " +
           fmt(a.loadWrench.z()) + " Nm) in the object frame";
}

std::string layoutSummaryText(const LayoutSummary& layout)
{
    if (layout.incomplete) {
        return "not checked (the layout is too large for the checks)";
    }
    const auto count = [](int n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
    return count(layout.errors, "error") + ", " + count(layout.warnings, "warning") +
           (layout.hasOutline ? "" : " (no outline: contacts not checked against the object)");
}

std::string qualityText(const GraspQuality& q)
{
    if (!q.forceClosure) {
        return "force closure: no (" + q.error + ")";
    }
    return "force closure: yes; epsilon L1 " + fmt(q.epsilonL1) + ", L-infinity " +
           (q.epsilonLInfinity
                ? fmt(*q.epsilonLInfinity)
                : std::string("not computed (over ") + std::to_string(maxLInfinityContacts) + " contacts)") +
           " (N per N of normal force; moments about (" + fmt(q.torqueOrigin.x() * 1e3) + ", " +
           fmt(q.torqueOrigin.y() * 1e3) + ") mm of the object frame over rho = " + fmt(q.characteristicLength * 1e3) +
           " mm)";
}

std::string analysisToJson(const Analysis& a, const Grasp& g, int indent)
{
    return analysisToJson(a, g, analysisReport(g, a), indent);
}

std::string analysisToText(const Analysis& a, const Grasp& g)
{
    return analysisToText(a, g, analysisReport(g, a));
}

std::string analysisToJson(const Analysis& a, const Grasp& g, const AnalysisReport& report, int indent)
{
    Json j;
    j["verdict"] = verdictName(a.verdict);
    j["stable"] = a.stable();
    j["reason"] = a.reason;
    j["hints"] = hintsJson(report.hints);
    const LayoutSummary& layout = report.layout;
    j["layout"] = {{"errors", layout.errors},
                   {"warnings", layout.warnings},
                   {"checked", !layout.incomplete},
                   {"has_outline", layout.hasOutline}};
    j["grasp_valid"] = graspValid(a.stable(), layout);
    j["load"] = loadJson(g, a);
    j["margin"] = marginJson(report.margin);
    const GraspQuality& quality = report.quality;
    j["force_closure"] = {{"closed", quality.forceClosure}, {"why", quality.error}};
    j["epsilon"] = {{"l1", quality.epsilonL1},
                    {"l_infinity", quality.epsilonLInfinity ? Json(*quality.epsilonLInfinity) : Json(nullptr)},
                    {"torque_origin", vec(quality.torqueOrigin)},
                    {"characteristic_length", quality.characteristicLength}};
    if (!a.valid()) {
        Json problems = Json::array();
        for (const GraspProblem& p : a.problems) {
            problems.push_back({{"path", p.path}, {"message", p.message}});
        }
        j["problems"] = problems;
        return j.dump(indent) + "\n";
    }
    j["in_equilibrium"] = a.inEquilibrium;
    j["wrench"] = vec(a.wrench);
    j["stiffness"] = rows(a.stiffness);
    // Directions immobilised at first order have no finite eigenvalue: they are under "immobility".
    const int allowed = 3 - a.immobilised;
    j["eigenvalues"] = vec(a.eigenvalues.head(allowed));
    j["eigenvectors"] = rows(a.eigenvectors.leftCols(allowed).transpose());
    if (const Immobility im = immobility(a, g); im.rigid) {
        const auto motions = [](const std::vector<ImmobilityMotion>& list, bool withEigenvalue) {
            Json out = Json::array();
            for (const ImmobilityMotion& m : list) {
                Json e = {{"direction", vec(m.direction)}, {"motion", m.words}};
                if (withEigenvalue) {
                    e["eigenvalue"] = m.eigenvalue;
                    e["behaviour"] = m.behaviour;
                }
                out.push_back(e);
            }
            return out;
        };
        j["immobility"] = {{"summary", im.summary},
                           {"first_order", motions(im.firstOrder, false)},
                           {"second_order", motions(im.secondOrder, true)}};
    }
    j["accuracy"] = {{"digits", a.accuracy.digits},
                     {"lambda_1_digits", a.accuracy.lambdaMinDigits},
                     {"stiffness_error", a.accuracy.stiffnessError},
                     {"warning", a.accuracy.warning}};
    Json torques = Json::array();
    Json fingers = Json::array();
    for (std::size_t i = 0; i < a.fingers.size(); ++i) {
        const FingerAnalysis& f = a.fingers[i];
        torques.push_back(vec(f.jointTorques));
        fingers.push_back({{"name", g.fingers[i].name},
                           {"wrench", vec(f.wrench)},
                           {"stiffness", rows(f.stiffness)},
                           {"joint_torques", vec(f.jointTorques)},
                           {"q", rows(f.q)},
                           {"internal_negative_modes", f.internalNegativeModes}});
    }
    j["joint_torques"] = torques;
    j["fingers"] = fingers;
    // The contact models, written when some contact rolls or sticks (a sliding grasp's JSON is the
    // paper's model's, as before).
    const std::vector<ContactModelLine> models = contactModelLines(a, g);
    if (!models.empty()) {
        Json contacts = Json::array();
        for (const ContactModelLine& m : models) {
            contacts.push_back({{"path", m.path},
                                {"contact_model", contactModelName(m.contact->model)},
                                {"friction", m.contact->friction},
                                {"tangential_force", m.contact->tangentialForce},
                                {"friction_needed", m.needed},
                                {"slips", m.slips}});
        }
        j["contact_models"] = contacts;
    }
    Json sens = Json::array();
    for (const Sensitivity& s : a.sensitivities) {
        sens.push_back({{"parameter", parameterPath(s)},
                        {"unit", parameterUnit(s, g)},
                        {"coefficient", s.coefficient},
                        {"direction", vec(s.direction)},
                        {"d_stiffness", rows(s.stiffnessDerivative())},
                        {"d_eigenvalues", vec(s.eigenvalueDerivatives)}});
        if (s.paired()) { // an off-diagonal joint_stiffness entry: dH = c (b d^T + d b^T) / 2
            sens.back()["paired_direction"] = vec(s.pairedDirection);
        }
    }
    j["sensitivities"] = sens;
    return j.dump(indent) + "\n";
}

std::vector<ContactModelLine> contactModelLines(const Analysis& a, const Grasp& g)
{
    std::vector<ContactModelLine> out;
    for (std::size_t i = 0; i < a.fingers.size() && i < g.fingers.size(); ++i) {
        const FingerAnalysis& f = a.fingers[i];
        for (std::size_t c = 0; c < f.contacts.size(); ++c) {
            ContactRef ref = f.contacts[c];
            ref.finger = static_cast<int>(i);
            const Contact* contact = contactAt(g, ref);
            if (contact == nullptr || contact->model == ContactModel::Sliding) {
                continue;
            }
            ContactModelLine line;
            line.path = contactPath(ref.finger, ref.joint, ref.contact);
            line.contact = contact;
            line.needed = f.frictionNeeded(static_cast<Eigen::Index>(c));
            line.slips = line.needed > contact->friction * (1.0 + tolerances::rounding);
            out.push_back(std::move(line));
        }
    }
    return out;
}

std::string analysisToText(const Analysis& a, const Grasp& g, const AnalysisReport& report)
{
    std::ostringstream out;
    out << "grasp: " << (g.name.empty() ? "(unnamed)" : g.name) << "\n";
    const LayoutSummary& layout = report.layout;
    if (layout.errors > 0 || layout.incomplete) {
        out << "LAYOUT INVALID: " << layoutSummaryText(layout)
            << " (prehensile-cli check lists them); the numbers below are about a grasp that cannot exist\n";
    }
    out << "verdict: " << verdictName(a.verdict) << " (" << a.reason << ")\n";
    out << hintsText(report.hints);
    out << "layout: " << layoutSummaryText(layout)
        << "; grasp valid: " << (graspValid(a.stable(), layout) ? "yes" : "no") << "\n";
    out << qualityText(report.quality) << "\n";
    out << loadText(g, a) << "\n";
    out << marginText(report.margin) << "\n";
    if (!a.valid()) {
        for (const GraspProblem& p : a.problems) {
            out << "  " << p.message << "\n";
        }
        return out.str();
    }
    out << "\nwrench G^fs (N, N, Nm): " << fmt(a.wrench.x(), "%.6e") << "  " << fmt(a.wrench.y(), "%.6e") << "  "
        << fmt(a.wrench.z(), "%.6e") << "\n";
    out << "\nstiffness H^fs (N/m, N/rad, Nm/rad):\n";
    for (int r = 0; r < 3; ++r) {
        out << "  ";
        for (int c = 0; c < 3; ++c) {
            out << fmt(a.stiffness(r, c), "%14.7g");
        }
        out << "\n";
    }
    if (!a.accuracy.warning.empty()) {
        out << "\nwarning: " << a.accuracy.warning << "\n";
    }
    const std::vector<ContactModelLine> models = contactModelLines(a, g);
    if (!models.empty()) {
        out << "\ncontacts that roll or stick (friction needed |f_t| / f_n of the coefficient):\n";
        for (const ContactModelLine& m : models) {
            out << "  " << m.path << ": " << contactModelName(m.contact->model)
                << ", f_t = " << fmt(m.contact->tangentialForce) << " N, needs " << fmt(m.needed) << " of "
                << fmt(m.contact->friction) << (m.slips ? "  SLIPS" : "") << "\n";
        }
    }
    const Immobility im = immobility(a, g);
    if (im.rigid) {
        out << "\nrigid surfaces (Rimon and Burdick): " << im.summary << "\n";
        for (const ImmobilityMotion& m : im.firstOrder) {
            out << "  immobilised at first order: " << m.words << "   v = (" << fmt(m.direction.x(), "%.6f") << ", "
                << fmt(m.direction.y(), "%.6f") << ", " << fmt(m.direction.z(), "%.6f") << ")\n";
        }
        for (const ImmobilityMotion& m : im.secondOrder) {
            out << "  free at first order, " << m.behaviour << " at second order (lambda " << fmt(m.eigenvalue)
                << "): " << m.words << "\n";
        }
    }
    out << "\neigenvalues (ascending) and unit eigenvectors (x, y, zeta):\n";
    for (int p = 0; p < 3 - a.immobilised; ++p) {
        out << "  lambda_" << p + 1 << " = " << fmt(a.eigenvalues(p), "%12.7g") << "   v = ("
            << fmt(a.eigenvectors(0, p), "%.6f") << ", " << fmt(a.eigenvectors(1, p), "%.6f") << ", "
            << fmt(a.eigenvectors(2, p), "%.6f") << ")\n";
    }
    out << "\njoint pre-torques tau_a, eq. (27):\n";
    for (std::size_t i = 0; i < a.fingers.size(); ++i) {
        out << "  fingers[" << i << "]" << (g.fingers[i].name.empty() ? "" : " " + g.fingers[i].name) << ":";
        for (Eigen::Index k = 0; k < a.fingers[i].jointTorques.size(); ++k) {
            out << "  " << fmt(a.fingers[i].jointTorques(k)) << " "
                << jointName(g, static_cast<int>(i), static_cast<int>(k));
        }
        if (a.fingers[i].jointTorques.size() == 0) {
            out << "  (no joints)";
        }
        out << "\n";
    }
    if (!a.sensitivities.empty()) {
        out << "\nsensitivities: dH/dp = c b b^T, d lambda_p/dp\n";
        for (const Sensitivity& s : a.sensitivities) {
            out << "  " << parameterPath(s) << " [" << parameterUnit(s, g) << "]\n      b = (" << fmt(s.direction.x())
                << ", " << fmt(s.direction.y()) << ", " << fmt(s.direction.z()) << ")  c = " << fmt(s.coefficient)
                << "  d lambda = (" << fmt(s.eigenvalueDerivatives(0)) << ", " << fmt(s.eigenvalueDerivatives(1))
                << ", " << fmt(s.eigenvalueDerivatives(2)) << ")\n";
        }
    }
    return out.str();
}

} // namespace prehensile
