// Writing project files: the canonical text that docs/file-format.md describes. The key order
// here is the order of the file; the reader accepts any order.
#include "io/JsonDocument.h"
#include "io/ProjectFile.h"
#include "io/ProjectVocabulary.h"
#include "io/SynergyJson.h"
#include "model/JointCoupling.h"

#include <array>

namespace prehensile {

namespace {

Json poseJson(const Pose2& pose)
{
    Json j;
    j["x"] = pose.x;
    j["y"] = pose.y;
    j["theta"] = pose.theta;
    return j;
}

Json outlineJson(const ObjectShape& shape)
{
    Json j;
    j["kind"] = nameOf(outlineKindNames, shape.kind);
    j["placement"] = poseJson(shape.placement);
    switch (shape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        j["radius"] = shape.radius;
        break;
    case OutlineKind::Ellipse:
        j["semi_axis_x"] = shape.semiAxisX;
        j["semi_axis_y"] = shape.semiAxisY;
        break;
    case OutlineKind::Stadium:
        j["radius"] = shape.radius;
        j["length"] = shape.length;
        break;
    case OutlineKind::RoundedPolygon:
        j["radius"] = shape.radius;
        j["vertices"] = Json::array();
        for (const Eigen::Vector2d& v : shape.vertices) {
            j["vertices"].push_back(Json::array({v.x(), v.y()}));
        }
        break;
    case OutlineKind::Path:
        j["segments"] = Json::array();
        for (const PathSegment& s : shape.path) {
            const auto point = [](const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); };
            Json segment;
            segment["kind"] = nameOf(pathSegmentKindNames, s.kind);
            segment["from"] = point(s.from);
            if (s.kind == PathSegmentKind::Bezier) {
                segment["control1"] = point(s.control1);
                segment["control2"] = point(s.control2);
            }
            segment["to"] = point(s.to);
            if (s.kind == PathSegmentKind::Arc) {
                segment["sweep"] = s.sweep;
            }
            j["segments"].push_back(std::move(segment));
        }
        break;
    }
    return j;
}

/// The diagonal always; the off-diagonals only when the matrix has any, so the usual diagonal
/// S_p stays three numbers. The upper triangle is written: S_p is symmetric.
Json surfaceStiffnessJson(const Eigen::Matrix3d& s, const std::array<bool, 3>& rigid)
{
    Json j;
    // a rigid axis has no number: "rigid" (version 6)
    j["x"] = rigid[0] ? Json("rigid") : Json(s(0, 0));
    j["y"] = rigid[1] ? Json("rigid") : Json(s(1, 1));
    j["zeta"] = rigid[2] ? Json("rigid") : Json(s(2, 2));
    if (s(0, 1) != 0.0 || s(0, 2) != 0.0 || s(1, 2) != 0.0) {
        j["xy"] = s(0, 1);
        j["x_zeta"] = s(0, 2);
        j["y_zeta"] = s(1, 2);
    }
    return j;
}

/// A surface material (version 7): S_p always, friction and the model when not the defaults.
Json materialJson(const SurfaceMaterial& m)
{
    Json j;
    j["surface_stiffness"] = surfaceStiffnessJson(m.surfaceStiffness, m.rigid);
    if (m.friction != 0.0) {
        j["friction"] = m.friction;
    }
    if (m.model != ContactModel::Sliding) {
        j["contact_model"] = nameOf(contactModelNames, m.model);
    }
    return j;
}

Json profileJson(const std::vector<ProfileSegment>& profile)
{
    Json array = Json::array();
    for (const ProfileSegment& s : profile) {
        Json j;
        j["side"] = nameOf(sideNames, s.side);
        j["position"] = s.position;
        j["surface_offset"] = s.surfaceOffset;
        j["normal_tilt"] = s.normalTilt;
        j["kappa_f"] = s.kappaFinger;
        j["half_length"] = s.halfLength;
        if (s.material) {
            j["material"] = materialJson(*s.material);
        }
        array.push_back(std::move(j));
    }
    return array;
}

Json contactsJson(const std::vector<Contact>& contacts, bool computedForces)
{
    Json array = Json::array();
    for (const Contact& c : contacts) {
        Json j;
        if (!c.pinned()) {
            // Where it lies (version 7); the geometry and material below are the element's, written
            // for readers of the file (the loader derives them again).
            j["on"] = nameOf(contactPlaceNames, c.on);
            if (c.on == ContactPlace::Segment) {
                j["segment"] = c.segment;
            }
            j["s"] = c.arc;
        }
        j["position"] = c.position;
        j["side"] = nameOf(sideNames, c.side);
        j["surface_offset"] = c.surfaceOffset;
        j["normal_tilt"] = c.normalTilt;
        j["kappa_f"] = c.kappaFinger;
        j["kappa_o"] = c.kappaObject;
        j["kappa_o_from_outline"] = c.kappaObjectFromOutline;
        j["surface_stiffness"] = surfaceStiffnessJson(c.surfaceStiffness, c.rigid);
        if (!computedForces) {
            j["normal_force"] = c.normalForce; // an actuated finger's are computed (version 8): not written
        }
        if (c.friction != 0.0) {
            j["friction"] = c.friction; // absent: frictionless, as every file before version 3
        }
        if (c.model != ContactModel::Sliding) {
            j["contact_model"] = nameOf(contactModelNames, c.model); // absent: sliding, as before version 5
        }
        if (c.tangentialForce != 0.0) {
            j["tangential_force"] = c.tangentialForce;
        }
        array.push_back(std::move(j));
    }
    return array;
}

Json jointJson(const Joint& joint, bool computedForces)
{
    Json j;
    j["type"] = nameOf(jointTypeNames, joint.type);
    j["offset_angle"] = joint.offsetAngle;
    j["q0"] = joint.initialValue;
    j["stiffness"] = joint.stiffness;
    if (joint.closingDirection != 0) {
        j["closing_direction"] = joint.closingDirection > 0 ? 1 : -1;
    }
    if (joint.hasMinValue()) {
        j["q_min"] = joint.minValue;
    }
    if (joint.hasMaxValue()) {
        j["q_max"] = joint.maxValue;
    }
    if (joint.restAngle) {
        j["rest_angle"] = *joint.restAngle; // version 8
    }
    j["length"] = joint.link.length;
    j["thickness"] = joint.link.thickness;
    j["contacts"] = contactsJson(joint.link.contacts, computedForces);
    // The profile and the surface material (version 7) only when there are any.
    if (!joint.link.profile.empty()) {
        j["profile"] = profileJson(joint.link.profile);
    }
    if (!(joint.link.surface == SurfaceMaterial{})) {
        j["surface"] = materialJson(joint.link.surface);
    }
    return j;
}

Json fingerJson(const Finger& finger)
{
    Json j;
    j["name"] = finger.name;
    j["base"] = poseJson(finger.base);
    const bool computed = forcesFromActuation(finger);
    j["contacts"] = contactsJson(finger.baseContacts, computed);
    j["joints"] = Json::array();
    for (const Joint& joint : finger.joints) {
        j["joints"].push_back(jointJson(joint, computed));
    }
    // The coupling and the tendons (version 8) only when there are any: a file without them reads
    // as before.
    if (!finger.jointStiffness.empty()) {
        j["joint_stiffness"] = finger.jointStiffness;
    }
    if (!finger.tendons.empty()) {
        j["tendons"] = Json::array();
        for (const Tendon& t : finger.tendons) {
            j["tendons"].push_back({{"radii", t.radii}, {"stiffness", t.stiffness}, {"tension", t.tension}});
        }
    }
    return j;
}

} // namespace

std::string serializeProject(const Grasp& grasp)
{
    Json root;
    root["format"] = projectFormatName;
    root["version"] = projectFormatVersion;
    root["name"] = grasp.name;
    root["description"] = grasp.description;
    root["object"]["pose"] = poseJson(grasp.objectPose);
    if (grasp.objectShape.kind != OutlineKind::None) {
        root["object"]["outline"] = outlineJson(grasp.objectShape);
    }
    // The loads (version 4) are written only when set: a file without them reads as before.
    const ObjectLoad& load = grasp.load;
    if (load.mass != 0.0) {
        root["object"]["mass"] = load.mass;
    }
    if (load.centreOfMass != Eigen::Vector2d::Zero()) {
        root["object"]["centre_of_mass"] = {{"x", load.centreOfMass.x()}, {"y", load.centreOfMass.y()}};
    }
    if (load.externalWrench != Eigen::Vector3d::Zero()) {
        root["object"]["external_wrench"] = {
            {"x", load.externalWrench.x()}, {"y", load.externalWrench.y()}, {"moment", load.externalWrench.z()}};
    }
    if (load.mass != 0.0 || load.gravity != ObjectLoad{}.gravity) {
        root["gravity"] = {{"x", load.gravity.x()}, {"y", load.gravity.y()}};
    }
    root["fingers"] = Json::array();
    for (const Finger& finger : grasp.fingers) {
        root["fingers"].push_back(fingerJson(finger));
    }
    // The palm (version 7) only when there is one: a file without it reads as before.
    if (grasp.palm) {
        Json points = Json::array();
        for (const Eigen::Vector2d& p : grasp.palm->points) {
            points.push_back({p.x(), p.y()});
        }
        root["palm"] = {{"points", points}, {"closed", grasp.palm->closed}, {"thickness", grasp.palm->thickness}};
    }
    // The synergies (version 9) only when there are any: a file without them reads as before.
    if (grasp.synergies.any() || !grasp.synergies.stiffness.empty()) {
        root["synergies"] = synergiesJson(grasp.synergies);
    }
    // dump writes the shortest digits that read back to the same double. Invalid UTF-8 in a
    // name is replaced rather than thrown: saving must not fail on a label.
    return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace prehensile
