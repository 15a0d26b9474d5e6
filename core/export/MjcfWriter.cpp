#include "export/MjcfWriter.h"

#include <cmath>
#include <cstdio>

namespace prehensile {

namespace {

std::string number(double v)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v == 0.0 ? 0.0 : v); // no "-0"
    return buffer;
}

const char* colour(const std::string& role)
{
    if (role == "object") {
        return "0.35 0.55 0.85 1";
    }
    if (role == "pad") {
        return "0.95 0.6 0.2 1";
    }
    return "0.6 0.6 0.6 1";
}

} // namespace

MjcfWriter::MjcfWriter(const std::string& modelName, double timestep) : name_(modelName), timestep_(timestep) {}

std::string MjcfWriter::list(std::initializer_list<double> values)
{
    std::string out;
    for (double v : values) {
        if (!out.empty()) {
            out += ' ';
        }
        out += number(v);
    }
    return out;
}

std::string MjcfWriter::zTurn(double angle)
{
    return list({std::cos(angle / 2.0), 0.0, 0.0, std::sin(angle / 2.0)});
}

std::string MjcfWriter::escaped(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

void MjcfWriter::element(std::string& out, int depth, const char* tag, Attributes attributes, bool close)
{
    out.append(static_cast<std::size_t>(2 * depth), ' ');
    out += '<';
    out += tag;
    for (const auto& [key, value] : attributes) {
        out += ' ';
        out += key;
        out += "=\"";
        out += escaped(value);
        out += '"';
    }
    out += close ? "/>\n" : ">\n";
}

void MjcfWriter::openBody(const std::string& name, const Transform2& placement)
{
    const Eigen::Vector3d pose = poseCoordinates(placement);
    element(world_, depth_, "body", {{"name", name}, {"pos", point(pose.head<2>())}, {"quat", zTurn(pose.z())}}, false);
    ++depth_;
}

void MjcfWriter::closeBody()
{
    --depth_;
    world_.append(static_cast<std::size_t>(2 * depth_), ' ');
    world_ += "</body>\n";
}

void MjcfWriter::joint(const JointSpec& s)
{
    element(world_, depth_, "joint",
            {{"name", s.name},
             {"type", s.slide ? "slide" : "hinge"},
             {"axis", s.slide ? point(s.axis) : std::string("0 0 1")},
             {"ref", number(s.reference)},
             {"stiffness", number(s.stiffness)},
             {"springref", number(s.springReference)},
             {"damping", number(s.damping)},
             {"armature", number(s.armature)}});
}

void MjcfWriter::inertial(const Eigen::Vector2d& centre, double mass, double izz, double halfDepth)
{
    // Out of the plane nothing moves; Ixx = Iyy keeps the triangle inequality of a real body.
    const double side = izz / 2.0 + mass * halfDepth * halfDepth / 3.0;
    element(world_, depth_, "inertial",
            {{"pos", point(centre)}, {"mass", number(mass)}, {"diaginertia", list({side, side, izz})}});
}

void MjcfWriter::linkBox(const std::string& name, double length, double thickness, double halfDepth)
{
    if (length <= 0.0 || thickness <= 0.0) {
        return;
    }
    element(world_, depth_, "geom",
            {{"name", name},
             {"type", "box"},
             {"size", list({length / 2.0, thickness / 2.0, halfDepth / 2.0})},
             {"pos", point(Eigen::Vector2d(length / 2.0, 0.0))},
             {"rgba", colour("")}});
}

void MjcfWriter::geom(Attributes attributes, const std::string& target, const std::string& role)
{
    std::string text;
    const bool onObject = target == "object";
    element(text, onObject ? 3 : depth_, "geom", attributes, false);
    text.pop_back(); // ">\n": append the colour and close
    text.pop_back();
    text += " rgba=\"";
    text += colour(role.empty() ? target : role);
    text += "\"/>\n";
    (onObject ? objectGeoms_ : world_) += text;
}

void MjcfWriter::prismMesh(const std::string& name, const Polygon2& polygon, double halfDepth)
{
    std::string vertices;
    for (double z : {-halfDepth, halfDepth}) {
        for (const Eigen::Vector2d& v : polygon) {
            if (!vertices.empty()) {
                vertices += "  ";
            }
            vertices += list({v.x(), v.y(), z});
        }
    }
    element(assets_, 2, "mesh", {{"name", name}, {"vertex", vertices}});
}

void MjcfWriter::object(const Pose2& pose, const Eigen::Vector2d& centre, double mass, double izz, double halfDepth,
                        double translationDamping, double rotationDamping)
{
    element(world_, 2, "body", {{"name", "object"}, {"pos", list({pose.x, pose.y, 0.0})}}, false);
    element(world_, 3, "joint",
            {{"name", "object.x"},
             {"type", "slide"},
             {"axis", "1 0 0"},
             {"ref", number(pose.x)},
             {"damping", number(translationDamping)}});
    element(world_, 3, "joint",
            {{"name", "object.y"},
             {"type", "slide"},
             {"axis", "0 1 0"},
             {"ref", number(pose.y)},
             {"damping", number(translationDamping)}});
    element(world_, 3, "joint",
            {{"name", "object.theta"},
             {"type", "hinge"},
             {"axis", "0 0 1"},
             {"ref", number(pose.theta)},
             {"damping", number(rotationDamping)}});
    const double side = izz / 2.0 + mass * halfDepth * halfDepth / 3.0;
    element(world_, 3, "inertial",
            {{"pos", point(centre)}, {"mass", number(mass)}, {"diaginertia", list({side, side, izz})}});
    world_ += objectGeoms_;
    world_ += "    </body>\n";
}

void MjcfWriter::pair(const PairSpec& s)
{
    element(contacts_, 2, "pair",
            {{"name", s.name},
             {"geom1", s.geom1},
             {"geom2", s.geom2},
             {"condim", std::to_string(s.condim)},
             {"friction", list({s.friction, s.friction, 0.0, 0.0, 0.0})},
             {"solref", list({-s.stiffness, -s.damping})},
             {"solimp", list({s.impedance, s.impedance, 0.001, 0.5, 2.0})},
             {"margin", number(s.margin)}});
}

void MjcfWriter::constantForce(const std::string& name, const std::string& joint, double bias0, double bias1)
{
    element(actuators_, 2, "general",
            {{"name", name},
             {"joint", joint},
             {"gainprm", "0"},
             {"biastype", "affine"},
             {"biasprm", list({bias0, bias1, 0.0})}});
}

std::string MjcfWriter::finish() const
{
    std::string out = "<mujoco model=\"" + escaped(name_) + "\">\n";
    out += "  <!-- Written by prehensile-cli export: docs/simulation.md says what it carries. -->\n";
    out += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out += "  <option timestep=\"" + number(timestep_) +
           "\" gravity=\"0 0 0\" cone=\"elliptic\" mpr_tolerance=\"1e-12\" mpr_iterations=\"100\" "
           "noslip_iterations=\"20\"/>\n";
    out += "  <default>\n    <geom contype=\"0\" conaffinity=\"0\"/>\n  </default>\n";
    if (!assets_.empty()) {
        out += "  <asset>\n" + assets_ + "  </asset>\n";
    }
    out += "  <worldbody>\n" + world_ + "  </worldbody>\n";
    if (!contacts_.empty()) {
        out += "  <contact>\n" + contacts_ + "  </contact>\n";
    }
    if (!actuators_.empty()) {
        out += "  <actuator>\n" + actuators_ + "  </actuator>\n";
    }
    out += "</mujoco>\n";
    return out;
}

} // namespace prehensile
