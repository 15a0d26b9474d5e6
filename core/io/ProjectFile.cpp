// Reading project files: text -> JSON document -> current version -> Grasp -> validateGrasp.
// Every step throws FieldError, caught once at the boundary, so nothing half-built escapes.
#include "io/ProjectFile.h"

#include "geometry/ContactGeometry.h"
#include "io/FieldError.h"
#include "io/JsonDocument.h"
#include "io/JsonReader.h"
#include "io/ProjectMigration.h"
#include "io/ProjectVocabulary.h"
#include "io/SynergyJson.h"
#include "model/JointCoupling.h"
#include "model/Validation.h"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <system_error>

namespace prehensile {

namespace {

Pose2 readPose(const Json& value, const std::string& path)
{
    const ObjectReader pose(value, path, {"x", "y", "theta"});
    return {pose.number("x"), pose.number("y"), pose.number("theta")};
}

double readPositive(const ObjectReader& object, std::string_view key)
{
    const double value = object.number(key);
    if (!(value > 0.0)) {
        throw FieldError(object.pathOf(key), "expected a positive number, got " + formatNumber(value));
    }
    return value;
}

/// An optional string (default empty) of at most maxBytes bytes of UTF-8.
std::string readText(const ObjectReader& object, std::string_view key, std::size_t maxBytes)
{
    const Json* value = object.optional(key);
    if (!value) {
        return {};
    }
    std::string text = readString(*value, object.pathOf(key));
    if (text.size() > maxBytes) {
        throw FieldError(object.pathOf(key), "expected a string of at most " + std::to_string(maxBytes) +
                                                 " bytes, got one of " + std::to_string(text.size()) + " bytes");
    }
    return text;
}

Eigen::Vector2d readVertex(const Json& value, const std::string& path)
{
    if (!value.is_array() || value.size() != 2) {
        const std::string got =
            value.is_array() ? "an array of " + std::to_string(value.size()) + " values" : describeJson(value);
        throw FieldError(path, "expected a point [x, y], got " + got);
    }
    return {readNumber(value[0], elementPath(path, 0)), readNumber(value[1], elementPath(path, 1))};
}

std::vector<Eigen::Vector2d> readPolygon(const Json& value, const std::string& path)
{
    // The count is bounded before anything is read (a hostile file); the rules of a polygon (3 to
    // maxOutlineVertices vertices enclosing an area, no crossing edges) are validateObjectShape's,
    // which the loader runs on the whole grasp: one home for them.
    const Json& array = readArray(value, path, maxOutlineVertices, "vertices");
    std::vector<Eigen::Vector2d> vertices;
    vertices.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        vertices.push_back(readVertex(array[i], elementPath(path, i)));
    }
    return vertices;
}

/// A path outline's segments (version 8). As for a polygon, the count is bounded before anything
/// is read and the rules of a path (closed, no crossing, no cusp) are validateObjectShape's.
std::vector<PathSegment> readPath(const Json& value, const std::string& path)
{
    const Json& array = readArray(value, path, GraspLimits::maxPathSegments, "segments");
    std::vector<PathSegment> segments;
    segments.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        const ObjectReader segment(array[i], elementPath(path, i));
        PathSegment s;
        s.kind = readChoice(segment.required("kind"), segment.pathOf("kind"), pathSegmentKindNames);
        const std::string context =
            "for a segment of kind \"" + std::string(nameOf(pathSegmentKindNames, s.kind)) + "\"";
        switch (s.kind) {
        case PathSegmentKind::Line:
            segment.allowOnly({"kind", "from", "to"}, context);
            break;
        case PathSegmentKind::Arc:
            segment.allowOnly({"kind", "from", "to", "sweep"}, context);
            s.sweep = segment.number("sweep");
            break;
        case PathSegmentKind::Bezier:
            segment.allowOnly({"kind", "from", "control1", "control2", "to"}, context);
            s.control1 = readVertex(segment.required("control1"), segment.pathOf("control1"));
            s.control2 = readVertex(segment.required("control2"), segment.pathOf("control2"));
            break;
        }
        s.from = readVertex(segment.required("from"), segment.pathOf("from"));
        s.to = readVertex(segment.required("to"), segment.pathOf("to"));
        segments.push_back(s);
    }
    return segments;
}

ObjectShape readOutline(const Json& value, const std::string& path)
{
    const ObjectReader outline(value, path);
    ObjectShape shape;
    shape.kind = readChoice(outline.required("kind"), outline.pathOf("kind"), outlineKindNames);
    const std::string context = "for kind \"" + std::string(nameOf(outlineKindNames, shape.kind)) + "\"";
    switch (shape.kind) {
    case OutlineKind::None:
        outline.allowOnly({"kind"}, context);
        return shape;
    case OutlineKind::Circle:
        outline.allowOnly({"kind", "placement", "radius"}, context);
        shape.radius = readPositive(outline, "radius");
        break;
    case OutlineKind::Ellipse:
        outline.allowOnly({"kind", "placement", "semi_axis_x", "semi_axis_y"}, context);
        shape.semiAxisX = readPositive(outline, "semi_axis_x");
        shape.semiAxisY = readPositive(outline, "semi_axis_y");
        break;
    case OutlineKind::Stadium:
        outline.allowOnly({"kind", "placement", "radius", "length"}, context);
        shape.radius = readPositive(outline, "radius");
        shape.length = readPositive(outline, "length");
        break;
    case OutlineKind::RoundedPolygon:
        outline.allowOnly({"kind", "placement", "radius", "vertices"}, context);
        // A corner radius of 0 is a sharp polygon, a shape designers use.
        shape.radius = outline.number("radius");
        if (shape.radius < 0.0) {
            throw FieldError(outline.pathOf("radius"), "expected a number >= 0 m, got " + formatNumber(shape.radius));
        }
        shape.vertices = readPolygon(outline.required("vertices"), outline.pathOf("vertices"));
        break;
    case OutlineKind::Path:
        outline.allowOnly({"kind", "placement", "segments"}, context);
        shape.path = readPath(outline.required("segments"), outline.pathOf("segments"));
        break;
    }
    if (const Json* placement = outline.optional("placement")) {
        shape.placement = readPose(*placement, outline.pathOf("placement"));
    }
    return shape;
}

/// A diagonal entry of S_p: a number, or "rigid" (stored as 0 with the axis marked rigid).
double readStiffnessAxis(const ObjectReader& s, std::string_view key, bool& rigid)
{
    const Json& value = s.required(key);
    if (value.is_string()) {
        if (value.get_ref<const std::string&>() != "rigid") {
            throw FieldError(s.pathOf(key), "expected a number (N/m, Nm/rad) or \"rigid\", got " +
                                                quoteForMessage(value.get_ref<const std::string&>()));
        }
        rigid = true;
        return 0.0;
    }
    rigid = false;
    return readNumber(value, s.pathOf(key));
}

void readSurfaceStiffness(const Json& value, const std::string& path, Eigen::Matrix3d& stiffness,
                          std::array<bool, 3>& rigid)
{
    const ObjectReader s(value, path, {"x", "y", "zeta", "xy", "x_zeta", "y_zeta"});
    const double xx = readStiffnessAxis(s, "x", rigid[0]);
    const double yy = readStiffnessAxis(s, "y", rigid[1]);
    const double zz = readStiffnessAxis(s, "zeta", rigid[2]);
    const double xy = s.number("xy", 0.0);
    const double xz = s.number("x_zeta", 0.0);
    const double yz = s.number("y_zeta", 0.0);
    stiffness << xx, xy, xz, //
        xy, yy, yz,          //
        xz, yz, zz;
}

/// A surface material (version 7): the link's "surface" or a segment's "material".
SurfaceMaterial readMaterial(const Json& value, const std::string& path)
{
    const ObjectReader material(value, path, {"surface_stiffness", "friction", "contact_model"});
    SurfaceMaterial m;
    readSurfaceStiffness(material.required("surface_stiffness"), material.pathOf("surface_stiffness"),
                         m.surfaceStiffness, m.rigid);
    m.friction = material.number("friction", 0.0);
    if (const Json* model = material.optional("contact_model")) {
        m.model = readChoice(*model, material.pathOf("contact_model"), contactModelNames);
    }
    return m;
}

ProfileSegment readSegment(const Json& value, const std::string& path)
{
    const ObjectReader segment(
        value, path, {"side", "position", "surface_offset", "normal_tilt", "kappa_f", "half_length", "material"});
    ProfileSegment s;
    s.side = readChoice(segment.required("side"), segment.pathOf("side"), sideNames);
    s.position = segment.number("position");
    s.surfaceOffset = segment.number("surface_offset");
    s.normalTilt = segment.number("normal_tilt", 0.0);
    s.kappaFinger = segment.number("kappa_f");
    s.halfLength = segment.number("half_length");
    if (const Json* material = segment.optional("material")) {
        s.material = readMaterial(*material, segment.pathOf("material"));
    }
    return s;
}

/// computedForces: the contact's finger is actuated (forcesFromActuation), so its normal force is
/// computed and the file has none (version 8); a placeholder of 1 N stands in the model until an
/// analysis derives it.
Contact readContact(const Json& value, const std::string& path, bool computedForces)
{
    const ObjectReader contact(value, path,
                               {"position", "side", "surface_offset", "normal_tilt", "kappa_f", "kappa_o",
                                "kappa_o_from_outline", "surface_stiffness", "normal_force", "friction",
                                "contact_model", "tangential_force", "on", "segment", "s"});
    Contact c;
    if (const Json* on = contact.optional("on")) {
        c.on = readChoice(*on, contact.pathOf("on"), contactPlaceNames);
    }
    // A contact on its link's profile (version 7) says where it lies; its geometry and material are
    // the element's (deriveContactGeometry, after reading), so the values written for readers are
    // optional. A pinned one has them all.
    const bool derived = !c.pinned();
    if (c.on == ContactPlace::Segment) {
        const Json& segment = contact.required("segment");
        if (!segment.is_number_integer() || segment.get<std::int64_t>() < 0 ||
            segment.get<std::int64_t>() >= GraspLimits::maxSegmentsPerLink) {
            throw FieldError(contact.pathOf("segment"), "expected the index of a profile segment (0 to " +
                                                            std::to_string(GraspLimits::maxSegmentsPerLink - 1) +
                                                            "), got " + describeJson(segment));
        }
        c.segment = static_cast<int>(segment.get<std::int64_t>());
    } else if (contact.optional("segment") != nullptr) {
        throw FieldError(contact.pathOf("segment"), std::string("only a contact on a segment has one (this one is ") +
                                                        contactPlaceName(c.on) + ")");
    }
    if (derived) {
        c.arc = contact.number("s");
    } else if (contact.optional("s") != nullptr) {
        throw FieldError(contact.pathOf("s"), "a pinned contact has no arc parameter (give \"on\" first)");
    }
    c.position = derived ? contact.number("position", 0.0) : contact.number("position");
    if (c.on == ContactPlace::Segment && contact.optional("side") == nullptr) {
        c.side = Side::Left; // the segment's
    } else {
        c.side = readChoice(contact.required("side"), contact.pathOf("side"), sideNames);
    }
    c.surfaceOffset = derived ? contact.number("surface_offset", 0.0) : contact.number("surface_offset");
    c.normalTilt = contact.number("normal_tilt", 0.0);
    c.kappaFinger = derived ? contact.number("kappa_f", 0.0) : contact.number("kappa_f");
    c.kappaObject = contact.number("kappa_o");
    c.kappaObjectFromOutline = contact.boolean("kappa_o_from_outline", false);
    if (const Json* stiffness =
            derived ? contact.optional("surface_stiffness") : &contact.required("surface_stiffness")) {
        readSurfaceStiffness(*stiffness, contact.pathOf("surface_stiffness"), c.surfaceStiffness, c.rigid);
    }
    if (!computedForces) {
        c.normalForce = contact.number("normal_force");
    } else if (contact.optional("normal_force") != nullptr) {
        throw FieldError(contact.pathOf("normal_force"),
                         "the finger's contact forces come from its actuation (every joint has a rest_angle and a "
                         "tendon pulls): they are computed, not typed; remove normal_force");
    } else {
        c.normalForce = actuatedForcePlaceholder;
    }
    c.friction = contact.number("friction", 0.0);
    if (const Json* model = contact.optional("contact_model")) {
        c.model = readChoice(*model, contact.pathOf("contact_model"), contactModelNames);
    }
    c.tangentialForce = contact.number("tangential_force", 0.0);
    return c;
}

/// The optional "contacts" array of a finger base or a link; the count is checked before any
/// contact is read so a huge array costs nothing.
std::vector<Contact> readContacts(const ObjectReader& owner, std::string_view tooMany, bool computedForces)
{
    std::vector<Contact> contacts;
    const Json* value = owner.optional("contacts");
    if (!value) {
        return contacts;
    }
    const std::string path = owner.pathOf("contacts");
    const Json& array = readArray(*value, path, GraspLimits::maxContactsPerLink, tooMany);
    contacts.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        contacts.push_back(readContact(array[i], elementPath(path, i), computedForces));
    }
    return contacts;
}

Joint readJoint(const Json& value, const std::string& path, bool computedForces)
{
    const ObjectReader joint(value, path,
                             {"type", "offset_angle", "q0", "stiffness", "closing_direction", "q_min", "q_max",
                              "rest_angle", "length", "thickness", "contacts", "profile", "surface"});
    Joint j;
    j.type = readChoice(joint.required("type"), joint.pathOf("type"), jointTypeNames);
    j.offsetAngle = joint.number("offset_angle", 0.0);
    j.initialValue = joint.number("q0");
    j.stiffness = joint.number("stiffness");
    if (const Json* closing = joint.optional("closing_direction")) {
        const bool whole = closing->is_number() && (closing->get<double>() == 1.0 || closing->get<double>() == -1.0);
        if (!whole) {
            throw FieldError(joint.pathOf("closing_direction"),
                             "expected 1 or -1 (the sense of q that closes the joint), got " + describeJson(*closing));
        }
        j.closingDirection = closing->get<double>() > 0.0 ? 1 : -1;
    }
    if (joint.optional("q_min") != nullptr) {
        j.minValue = joint.number("q_min");
    }
    if (joint.optional("q_max") != nullptr) {
        j.maxValue = joint.number("q_max");
    }
    if (joint.optional("rest_angle") != nullptr) {
        j.restAngle = joint.number("rest_angle");
    }
    j.link.length = joint.number("length");
    j.link.thickness = joint.number("thickness", 0.0);
    j.link.contacts = readContacts(joint, "contacts per link", computedForces);
    if (const Json* profile = joint.optional("profile")) {
        const std::string profilePath = joint.pathOf("profile");
        const Json& array = readArray(*profile, profilePath, GraspLimits::maxSegmentsPerLink, "segments per link");
        for (std::size_t i = 0; i < array.size(); ++i) {
            j.link.profile.push_back(readSegment(array[i], elementPath(profilePath, i)));
        }
    }
    if (const Json* surface = joint.optional("surface")) {
        j.link.surface = readMaterial(*surface, joint.pathOf("surface"));
    }
    return j;
}

/// forcesFromActuation of a finger object not yet read: joints, each with a "rest_angle", and a
/// tendon whose "tension" is a number > 0. A value of the wrong type is reported where it is read.
bool actuatedInDocument(const Json& finger)
{
    if (!finger.is_object() || !finger.contains("joints") || !finger.contains("tendons")) {
        return false;
    }
    const Json& joints = finger["joints"];
    if (!joints.is_array() || joints.empty()) {
        return false;
    }
    for (const Json& j : joints) {
        if (!j.is_object() || !j.contains("rest_angle")) {
            return false;
        }
    }
    const Json& tendons = finger["tendons"];
    if (!tendons.is_array()) {
        return false;
    }
    for (const Json& t : tendons) {
        if (t.is_object() && t.contains("tension") && t["tension"].is_number() && t["tension"].get<double>() > 0.0) {
            return true;
        }
    }
    return false;
}

/// The optional "joint_stiffness" of a finger (version 8): rows of numbers, at most maxJoints of
/// maxJoints each; the shape, the symmetry and the definiteness are validateJointCoupling's.
std::vector<std::vector<double>> readJointStiffness(const Json& value, const std::string& path)
{
    const Json& rows = readArray(value, path, GraspLimits::maxJoints, "rows of joint_stiffness");
    std::vector<std::vector<double>> out(rows.size());
    for (std::size_t a = 0; a < rows.size(); ++a) {
        const std::string rowPath = elementPath(path, a);
        const Json& row = readArray(rows[a], rowPath, GraspLimits::maxJoints, "entries of a joint_stiffness row");
        out[a].reserve(row.size());
        for (std::size_t b = 0; b < row.size(); ++b) {
            out[a].push_back(readNumber(row[b], elementPath(rowPath, b)));
        }
    }
    return out;
}

/// One tendon (version 8): {"radii": [m per joint], "stiffness": N/m, "tension": N}.
Tendon readTendon(const Json& value, const std::string& path)
{
    const ObjectReader tendon(value, path, {"radii", "stiffness", "tension"});
    Tendon t;
    const std::string radiiPath = tendon.pathOf("radii");
    const Json& radii = readArray(tendon.required("radii"), radiiPath, GraspLimits::maxJoints, "radii per tendon");
    t.radii.reserve(radii.size());
    for (std::size_t j = 0; j < radii.size(); ++j) {
        t.radii.push_back(readNumber(radii[j], elementPath(radiiPath, j)));
    }
    if (const Json* stiffness = tendon.optional("stiffness"); stiffness && stiffness->is_string()) {
        throw FieldError(tendon.pathOf("stiffness"), "expected a number >= 0 N/m (0: a force-controlled motor), got " +
                                                         describeJson(*stiffness) +
                                                         " (an inextensible tendon is not supported yet)");
    }
    t.stiffness = tendon.number("stiffness", 0.0);
    t.tension = tendon.number("tension", 0.0);
    return t;
}

Finger readFinger(const Json& value, const std::string& path)
{
    const ObjectReader finger(value, path, {"name", "base", "contacts", "joints", "joint_stiffness", "tendons"});
    Finger f;
    f.name = readText(finger, "name", maxNameBytes);
    f.base = readPose(finger.required("base"), finger.pathOf("base"));
    // Whether the forces come from the actuation, from the document (as forcesFromActuation on
    // the model), before any contact is read: its contacts then have no normal_force.
    const bool computed = actuatedInDocument(value);
    f.baseContacts = readContacts(finger, "contacts on a base", computed);
    if (const Json* joints = finger.optional("joints")) {
        const std::string jointsPath = finger.pathOf("joints");
        const Json& array = readArray(*joints, jointsPath, GraspLimits::maxJoints, "joints per finger");
        f.joints.reserve(array.size());
        for (std::size_t i = 0; i < array.size(); ++i) {
            f.joints.push_back(readJoint(array[i], elementPath(jointsPath, i), computed));
        }
    }
    if (const Json* coupling = finger.optional("joint_stiffness")) {
        f.jointStiffness = readJointStiffness(*coupling, finger.pathOf("joint_stiffness"));
    }
    if (const Json* tendons = finger.optional("tendons")) {
        const std::string tendonsPath = finger.pathOf("tendons");
        const Json& array = readArray(*tendons, tendonsPath, GraspLimits::maxTendonsPerFinger, "tendons per finger");
        f.tendons.reserve(array.size());
        for (std::size_t t = 0; t < array.size(); ++t) {
            f.tendons.push_back(readTendon(array[t], elementPath(tendonsPath, t)));
        }
    }
    return f;
}

/// The optional top-level "palm" (version 7): {"points": [[x, y], ...], "closed": bool, "thickness": m}.
/// The count is bounded before anything is read; the rest of the rules are validatePalm's.
Palm readPalm(const Json& value)
{
    const ObjectReader palm(value, "palm", {"points", "closed", "thickness"});
    Palm p;
    const std::string path = palm.pathOf("points");
    const Json& array = readArray(palm.required("points"), path, PalmLimits::maxPoints, "palm points");
    p.points.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        p.points.push_back(readVertex(array[i], elementPath(path, i)));
    }
    p.closed = palm.boolean("closed", false);
    p.thickness = readPositive(palm, "thickness");
    return p;
}

/// Reads a document of the current version.
Grasp readGrasp(const Json& document)
{
    const ObjectReader root(
        document, "",
        {"format", "version", "name", "description", "object", "gravity", "fingers", "palm", "synergies"});
    Grasp g;
    g.name = readText(root, "name", maxNameBytes);
    g.description = readText(root, "description", maxDescriptionBytes);
    const ObjectReader object(root.required("object"), "object",
                              {"pose", "outline", "mass", "centre_of_mass", "external_wrench"});
    g.objectPose = readPose(object.required("pose"), object.pathOf("pose"));
    if (const Json* outline = object.optional("outline")) {
        g.objectShape = readOutline(*outline, object.pathOf("outline"));
    }
    g.load.mass = object.number("mass", 0.0);
    if (const Json* com = object.optional("centre_of_mass")) {
        const ObjectReader point(*com, object.pathOf("centre_of_mass"), {"x", "y"});
        g.load.centreOfMass = {point.number("x"), point.number("y")};
    }
    if (const Json* wrench = object.optional("external_wrench")) {
        const ObjectReader w(*wrench, object.pathOf("external_wrench"), {"x", "y", "moment"});
        g.load.externalWrench = {w.number("x", 0.0), w.number("y", 0.0), w.number("moment", 0.0)};
    }
    if (const Json* gravity = root.optional("gravity")) {
        const ObjectReader v(*gravity, "gravity", {"x", "y"});
        g.load.gravity = {v.number("x"), v.number("y")};
    }
    const Json& fingers = readArray(root.required("fingers"), "fingers", GraspLimits::maxFingers, "fingers");
    g.fingers.reserve(fingers.size());
    for (std::size_t i = 0; i < fingers.size(); ++i) {
        g.fingers.push_back(readFinger(fingers[i], elementPath("fingers", i)));
    }
    if (const Json* palm = root.optional("palm")) {
        g.palm = readPalm(*palm);
    }
    if (const Json* synergies = root.optional("synergies")) {
        g.synergies = readSynergies(*synergies); // version 9
    }
    return g;
}

/// The first value the model refuses. Degenerate grasps load: their analysis says why.
std::optional<ProjectFileError> firstInvalidValue(const Grasp& grasp)
{
    for (const GraspProblem& problem : validateGrasp(grasp)) {
        if (problem.kind == ProblemKind::InvalidValue) {
            return ProjectFileError{problem.path, problem.message};
        }
    }
    return std::nullopt;
}

std::string tooLarge(std::size_t bytes)
{
    return "the file is too large (" + std::to_string(bytes) + " bytes, a project file has at most " +
           std::to_string(maxProjectFileBytes) + ")";
}

bool isBlank(const std::string& text)
{
    return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

/// The two numbers with the fewest significant digits (6 at least) that tell them apart.
std::pair<std::string, std::string> distinguished(double a, double b)
{
    for (int digits = 6;; ++digits) {
        std::ostringstream x;
        std::ostringstream y;
        x.precision(digits);
        y.precision(digits);
        x << a;
        y << b;
        if (x.str() != y.str() || digits >= 17) {
            return {x.str(), y.str()};
        }
    }
}

/// One source of truth for every derived value (deriveContactGeometry): a contact on its link's
/// profile takes its geometry and material from its element, and a contact whose kappa_o follows
/// the outline takes the outline's curvature at load, as every edit in the editor does, so the
/// editor and the CLI analyse the same grasp whatever the file's stored values. Each value changed
/// is a note. (An outline's curvature is finite, so the grasp stays valid; kappa_o + kappa_f <= 0 is
/// a degenerate grasp, which loads and whose analysis names the field.)
void takeDerivedValues(Grasp& grasp, std::vector<std::string>& notes)
{
    std::vector<DerivedChange> changes;
    if (!deriveContactGeometry(grasp, &changes)) {
        return;
    }
    for (const DerivedChange& c : changes) {
        const std::string path = contactPath(c.ref.finger, c.ref.joint, c.ref.contact) + "." + c.field;
        if (c.field == "kappa_o") {
            const auto [before, after] = distinguished(c.before, c.after);
            notes.push_back(path + ": " + before +
                            " 1/m in the file, but kappa_o_from_outline is set and the outline's curvature there is " +
                            after + " 1/m; the outline's value is used (saving writes it)");
        } else if (c.field == "side" || c.field == "surface_stiffness" || c.field == "rigid" ||
                   c.field == "contact_model") {
            notes.push_back(path + ": the file's value is not that of the profile element the contact lies on; the "
                                   "element's is used (saving writes it)");
        } else {
            const auto [before, after] = distinguished(c.before, c.after);
            notes.push_back(path + ": " + before + " in the file, but the profile element the contact lies on gives " +
                            after + "; the element's value is used (saving writes it)");
        }
    }
}

LoadResult failure(const std::string& message)
{
    return {std::nullopt, {"", message}, {}};
}

} // namespace

LoadResult parseProject(const std::string& text)
{
    try {
        if (text.size() > maxProjectFileBytes) {
            throw FieldError("", tooLarge(text.size()));
        }
        if (isBlank(text)) {
            throw FieldError("", "the file is empty (expected a JSON object)");
        }
        Json document = parseJsonDocument(text);
        if (!document.is_object()) {
            throw FieldError("", "expected a JSON object at the top level, got " + describeJson(document));
        }
        const int version = projectFormatVersionOf(document);
        Grasp grasp = readGrasp(migrate(std::move(document), version));
        if (version < 7) {
            // The one step of the migration to version 7 taken on the model, where its rule lives:
            // each contact's pad becomes a profile segment its contact lies on (padsToProfile).
            for (Finger& finger : grasp.fingers) {
                for (Joint& joint : finger.joints) {
                    padsToProfile(joint.link);
                }
            }
        }
        if (std::optional<ProjectFileError> invalid = firstInvalidValue(grasp)) {
            return {std::nullopt, std::move(*invalid), {}};
        }
        std::vector<std::string> notes;
        takeDerivedValues(grasp, notes);
        if (std::optional<ProjectFileError> invalid = firstInvalidValue(grasp)) {
            return {std::nullopt, std::move(*invalid), {}}; // what the profile gives, checked too
        }
        return {std::move(grasp), {}, std::move(notes)};
    } catch (const FieldError& e) {
        return {std::nullopt, {e.path(), e.message()}, {}};
    } catch (const nlohmann::json::exception& e) {
        // Not expected: every access above is checked first. Still a message, never a crash.
        return failure(std::string("cannot read the project: ") + e.what());
    }
}

LoadResult loadProjectFile(const std::string& filePath)
{
    namespace fs = std::filesystem;
    const std::string quoted = "\"" + filePath + "\"";
    std::error_code ec;
    const fs::file_status status = fs::status(filePath, ec);
    if (ec) {
        return failure("cannot open " + quoted + ": " + ec.message());
    }
    if (fs::is_directory(status)) {
        return failure("cannot open " + quoted + ": " + std::make_error_code(std::errc::is_a_directory).message());
    }
    if (!fs::is_regular_file(status)) {
        return failure("cannot open " + quoted + ": not a regular file");
    }
    // The size is checked before reading, and again while reading in case the file grows.
    if (const auto size = fs::file_size(filePath, ec); !ec && size > maxProjectFileBytes) {
        return failure("cannot read " + quoted + ": " + tooLarge(size));
    }
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(filePath.c_str(), "rb"), &std::fclose);
    if (!file) {
        return failure("cannot open " + quoted + ": " + std::generic_category().message(errno));
    }
    std::string text;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, got);
        if (text.size() > maxProjectFileBytes) {
            return failure("cannot read " + quoted + ": " + tooLarge(text.size()));
        }
    }
    if (std::ferror(file.get())) {
        return failure("cannot read " + quoted + ": " + std::generic_category().message(errno));
    }
    // The file's name leads every message of its text too ("hand.grasp.json: line 26, column 21:
    // JSON syntax error: ..."), so whoever shows it (the CLI, the editor, Python) names the file.
    LoadResult r = parseProject(text);
    if (!r.ok()) {
        r.error.message = filePath + ": " + r.error.message;
    }
    return r;
}

SafeWriteResult saveProjectFile(const std::string& filePath, const Grasp& grasp)
{
    const std::string text = serializeProject(grasp);
    if (const LoadResult back = parseProject(text); !back.ok()) {
        return {"cannot write " + filePath + ": the project would not load back: " + back.error.message};
    }
    SafeWriteOptions options;
    options.verify = [](std::string_view bytes) -> std::string {
        const LoadResult back = parseProject(std::string(bytes));
        return back.ok() ? std::string() : "the bytes on disk do not load: " + back.error.message;
    };
    return writeFileSafely(filePath, text, options);
}

} // namespace prehensile
