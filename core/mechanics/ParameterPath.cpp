#include "mechanics/ParameterPath.h"

#include "model/PartPath.h"

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <vector>

namespace prehensile {

namespace {

std::string allowedList(std::initializer_list<const char*> keys)
{
    std::string s = "(allowed: ";
    bool first = true;
    for (const char* k : keys) {
        s += (first ? "\"" : ", \"") + std::string(k) + "\"";
        first = false;
    }
    return s + ")";
}

/// Walks the parts of a path, keeping the text consumed so far for messages.
class PathWalker {
public:
    PathWalker(const std::vector<PathPart>& parts, ParameterResolution& out) : parts_(parts), out_(out) {}

    bool atEnd() const { return at_ >= parts_.size(); }
    const PathPart* next()
    {
        if (atEnd()) {
            return nullptr;
        }
        const PathPart* p = &parts_[at_++];
        consumed_ += (consumed_.empty() ? "" : ".") + p->text;
        return p;
    }
    std::string consumed() const { return consumed_; }
    bool fail(const std::string& why)
    {
        out_.error = consumed_ + ": " + why;
        return false;
    }
    /// The next part must be `key[index]` with index < count.
    bool indexed(const PathPart& p, std::size_t count, const char* what)
    {
        if (!p.index) {
            return fail("expected an index, as in " + p.key + "[0]");
        }
        if (*p.index >= count) {
            const std::string owner = consumed_.substr(0, consumed_.size() - p.text.size());
            return fail("there " + std::string(count == 1 ? "is " : "are ") + std::to_string(count) + " " + what +
                        (count == 0 ? ""
                                    : " (" + owner + p.key + "[0] to " + owner + p.key + "[" +
                                          std::to_string(count - 1) + "])"));
        }
        return true;
    }
    bool notIndexed(const PathPart& p) { return p.index ? fail("is not a list; no index expected") : true; }
    bool expectEnd()
    {
        if (!atEnd()) {
            const PathPart* extra = next();
            return fail("unexpected part \"" + extra->text + "\" after a scalar parameter");
        }
        return true;
    }

private:
    const std::vector<PathPart>& parts_;
    ParameterResolution& out_;
    std::size_t at_ = 0;
    std::string consumed_;
};

bool resolvePose(PathWalker& walk, Pose2& pose, ParameterResolution& out)
{
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected one of x, y, theta " + allowedList({"x", "y", "theta"}));
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    double* entry = p->key == "x" ? &pose.x : p->key == "y" ? &pose.y : p->key == "theta" ? &pose.theta : nullptr;
    if (entry == nullptr) {
        return walk.fail("unknown parameter " + allowedList({"x", "y", "theta"}));
    }
    out.ref = ParameterRef(entry, nullptr, nullptr);
    out.unit = p->key == "theta" ? "rad" : "m";
    return walk.expectEnd();
}

/// The components of a vector of the loads: keys[k] is component k.
bool resolveComponents(PathWalker& walk, double* values, std::initializer_list<const char*> keys,
                       std::initializer_list<const char*> units, ParameterResolution& out)
{
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected a component " + allowedList(keys));
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    std::size_t k = 0;
    for (const char* key : keys) {
        if (p->key == key) {
            out.ref = ParameterRef(values + k, nullptr, nullptr);
            out.unit = *(units.begin() + static_cast<std::ptrdiff_t>(std::min(k, units.size() - 1)));
            return walk.expectEnd();
        }
        ++k;
    }
    return walk.fail("unknown component " + allowedList(keys));
}

bool resolveContact(PathWalker& walk, Contact& c, ParameterResolution& out)
{
    const PathPart* p = walk.next();
    static constexpr const char* fieldsHelp =
        "(allowed: \"position\", \"surface_offset\", \"normal_tilt\", \"kappa_f\", \"kappa_o\", \"normal_force\", "
        "\"friction\", \"tangential_force\", \"surface_stiffness\")";
    if (p == nullptr) {
        return walk.fail(std::string("expected a contact parameter ") + fieldsHelp);
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    struct Field {
        const char* key;
        double* entry;
        const char* unit;
        ContactValue value;
    };
    const Field fields[] = {{"position", &c.position, "m", ContactValue::Geometry},
                            {"surface_offset", &c.surfaceOffset, "m", ContactValue::Geometry},
                            {"normal_tilt", &c.normalTilt, "rad", ContactValue::Geometry},
                            {"kappa_f", &c.kappaFinger, "1/m", ContactValue::Geometry},
                            {"kappa_o", &c.kappaObject, "1/m", ContactValue::KappaObject},
                            {"normal_force", &c.normalForce, "N", ContactValue::Force},
                            {"friction", &c.friction, "1", ContactValue::Material},
                            {"tangential_force", &c.tangentialForce, "N", ContactValue::Force}};
    for (const Field& f : fields) {
        if (p->key == f.key) {
            out.ref = ParameterRef(f.entry, nullptr, &c, f.value);
            out.unit = f.unit;
            return walk.expectEnd();
        }
    }
    if (p->key != "surface_stiffness") {
        return walk.fail(std::string("unknown parameter ") + fieldsHelp);
    }
    const PathPart* e = walk.next();
    const auto entries = {"x", "y", "zeta", "xy", "x_zeta", "y_zeta"};
    if (e == nullptr) {
        return walk.fail("expected an entry of S_p " + allowedList(entries));
    }
    if (!walk.notIndexed(*e)) {
        return false;
    }
    Eigen::Matrix3d& s = c.surfaceStiffness;
    struct Entry {
        const char* key;
        int row;
        int col;
        const char* unit;
    };
    static constexpr Entry table[] = {{"x", 0, 0, "N/m"},  {"y", 1, 1, "N/m"},        {"zeta", 2, 2, "Nm/rad"},
                                      {"xy", 0, 1, "N/m"}, {"x_zeta", 0, 2, "N/rad"}, {"y_zeta", 1, 2, "N/rad"}};
    for (const Entry& t : table) {
        if (e->key == t.key) {
            if (c.rigid[static_cast<std::size_t>(t.row)] || c.rigid[static_cast<std::size_t>(t.col)]) {
                return walk.fail(std::string("the surface is rigid along ") +
                                 (c.rigid[static_cast<std::size_t>(t.row)] ? table[t.row].key : table[t.col].key) +
                                 ": it has no stiffness to set (give the axis a stiffness first)");
            }
            out.ref =
                ParameterRef(&s(t.row, t.col), t.row == t.col ? nullptr : &s(t.col, t.row), &c, ContactValue::Material);
            out.unit = t.unit;
            return walk.expectEnd();
        }
    }
    return walk.fail("unknown entry of S_p " + allowedList(entries));
}

bool resolveJoint(PathWalker& walk, Joint& joint, ParameterResolution& out)
{
    const auto keys = {"q0", "offset_angle", "stiffness", "length", "contacts"};
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected a joint parameter " + allowedList(keys));
    }
    const bool revolute = joint.type == JointType::Revolute;
    if (p->key == "contacts") {
        return walk.indexed(*p, joint.link.contacts.size(), "contacts on this link") &&
               resolveContact(walk, joint.link.contacts[*p->index], out);
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    if (p->key == "q0") {
        out.ref = ParameterRef(&joint.initialValue, nullptr, nullptr);
        out.unit = revolute ? "rad" : "m";
    } else if (p->key == "offset_angle") {
        out.ref = ParameterRef(&joint.offsetAngle, nullptr, nullptr);
        out.unit = "rad";
    } else if (p->key == "stiffness") {
        out.ref = ParameterRef(&joint.stiffness, nullptr, nullptr);
        out.unit = revolute ? "Nm/rad" : "N/m";
    } else if (p->key == "length") {
        out.ref = ParameterRef(&joint.link.length, nullptr, nullptr);
        out.unit = "m";
    } else {
        return walk.fail("unknown parameter " + allowedList(keys));
    }
    return walk.expectEnd();
}

/// object.outline.{radius, semi_axis_x, semi_axis_y, length, placement.{x, y, theta}}: the sizes
/// of the outline and where it lies in the object frame (its kind and polygon vertices are not
/// scalars). The analysis sees them through the kappa_o of the contacts that follow the outline.
bool resolveOutline(PathWalker& walk, ObjectShape& shape, ParameterResolution& out)
{
    const auto keys = {"radius", "semi_axis_x", "semi_axis_y", "length", "placement"};
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected an outline parameter " + allowedList(keys));
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    out.outline = true;
    if (p->key == "placement") {
        return resolvePose(walk, shape.placement, out);
    }
    double* entry = p->key == "radius"        ? &shape.radius
                    : p->key == "semi_axis_x" ? &shape.semiAxisX
                    : p->key == "semi_axis_y" ? &shape.semiAxisY
                    : p->key == "length"      ? &shape.length
                                              : nullptr;
    if (entry == nullptr) {
        return walk.fail("unknown parameter " + allowedList(keys));
    }
    out.ref = ParameterRef(entry, nullptr, nullptr);
    out.unit = "m";
    return walk.expectEnd();
}

/// fingers[i].tendons[k].{stiffness, tension, radii[j]} (version 8).
bool resolveTendon(PathWalker& walk, Tendon& tendon, ParameterResolution& out)
{
    const auto keys = {"stiffness", "tension", "radii"};
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected a tendon parameter " + allowedList(keys));
    }
    if (p->key == "radii") {
        if (!walk.indexed(*p, tendon.radii.size(), "radii on this tendon")) {
            return false;
        }
        out.ref = ParameterRef(&tendon.radii[*p->index], nullptr, nullptr);
        out.unit = "m";
        return walk.expectEnd();
    }
    if (!walk.notIndexed(*p)) {
        return false;
    }
    if (p->key == "stiffness") {
        out.ref = ParameterRef(&tendon.stiffness, nullptr, nullptr);
        out.unit = "N/m";
    } else if (p->key == "tension") {
        out.ref = ParameterRef(&tendon.tension, nullptr, nullptr);
        out.unit = "N";
    } else {
        return walk.fail("unknown parameter " + allowedList(keys));
    }
    return walk.expectEnd();
}

bool resolveFinger(PathWalker& walk, Finger& finger, ParameterResolution& out)
{
    const auto keys = {"base", "contacts", "joints", "tendons"};
    const PathPart* p = walk.next();
    if (p == nullptr) {
        return walk.fail("expected a finger parameter " + allowedList(keys));
    }
    if (p->key == "base") {
        return walk.notIndexed(*p) && resolvePose(walk, finger.base, out);
    }
    if (p->key == "contacts") {
        return walk.indexed(*p, finger.baseContacts.size(), "palm contacts on this finger") &&
               resolveContact(walk, finger.baseContacts[*p->index], out);
    }
    if (p->key == "joints") {
        return walk.indexed(*p, finger.joints.size(), "joints on this finger") &&
               resolveJoint(walk, finger.joints[*p->index], out);
    }
    if (p->key == "tendons") {
        return walk.indexed(*p, finger.tendons.size(), "tendons on this finger") &&
               resolveTendon(walk, finger.tendons[*p->index], out);
    }
    return walk.fail("unknown key " + allowedList(keys));
}

/// synergies.stiffness[k] (version 9): k_z of synergy k, Nm/rad (a rigid one reads +infinity).
bool resolveSynergies(PathWalker& walk, Synergies& synergies, ParameterResolution& out)
{
    const PathPart* p = walk.next();
    if (p == nullptr || p->key != "stiffness") {
        return walk.fail(std::string(p == nullptr ? "expected a synergy parameter " : "unknown parameter ") +
                         allowedList({"stiffness"}));
    }
    if (!walk.indexed(*p, synergies.stiffness.size(), "synergies")) {
        return false;
    }
    out.ref = ParameterRef(&synergies.stiffness[*p->index], nullptr, nullptr);
    out.unit = "Nm/rad";
    return walk.expectEnd();
}

} // namespace

ParameterResolution resolveParameter(Grasp& grasp, std::string_view path)
{
    ParameterResolution out;
    std::vector<PathPart> parts;
    if (!splitPath(path, parts, out.error)) {
        return out;
    }
    PathWalker walk(parts, out);
    const PathPart* p = walk.next();
    bool ok = false;
    if (p->key == "object") {
        const PathPart* next = walk.notIndexed(*p) ? walk.next() : nullptr;
        if (out.error.empty()) {
            static constexpr const char* objectKeys =
                "(allowed: \"pose\", \"outline\", \"mass\", \"centre_of_mass\", \"external_wrench\")";
            if (next == nullptr) {
                ok = walk.fail(std::string("expected a key ") + objectKeys);
            } else if (next->key == "pose" && !next->index) {
                ok = resolvePose(walk, grasp.objectPose, out);
            } else if (next->key == "outline" && !next->index) {
                ok = resolveOutline(walk, grasp.objectShape, out);
            } else if (next->key == "mass" && !next->index) {
                out.ref = ParameterRef(&grasp.load.mass, nullptr, nullptr);
                out.unit = "kg";
                ok = walk.expectEnd();
            } else if (next->key == "centre_of_mass" && !next->index) {
                ok = resolveComponents(walk, grasp.load.centreOfMass.data(), {"x", "y"}, {"m"}, out);
            } else if (next->key == "external_wrench" && !next->index) {
                ok = resolveComponents(walk, grasp.load.externalWrench.data(), {"x", "y", "moment"}, {"N", "N", "Nm"},
                                       out);
            } else {
                ok = walk.fail(std::string("unknown key ") + objectKeys);
            }
        }
    } else if (p->key == "fingers") {
        ok = walk.indexed(*p, grasp.fingers.size(), "fingers") && resolveFinger(walk, grasp.fingers[*p->index], out);
    } else if (p->key == "synergies") {
        ok = walk.notIndexed(*p) && resolveSynergies(walk, grasp.synergies, out);
    } else if (p->key == "gravity") {
        ok = walk.notIndexed(*p) && resolveComponents(walk, grasp.load.gravity.data(), {"x", "y"}, {"m/s^2"}, out);
    } else {
        ok = walk.fail("unknown key (allowed: \"object\", \"gravity\", \"fingers\", \"synergies\")");
    }
    if (!ok && out.error.empty()) {
        out.error = std::string(path) + ": not a parameter";
    }
    if (!ok) {
        out.ref = ParameterRef();
        out.unit.clear();
        out.outline = false;
    }
    return out;
}

} // namespace prehensile
