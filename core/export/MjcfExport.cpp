#include "export/MjcfExport.h"

#include "export/MjcfWriter.h"
#include "geometry/ConvexDecomposition.h"
#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "mechanics/Actuation.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/Load.h"
#include "model/PartPath.h"
#include "model/Tolerances.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace prehensile {

namespace {

constexpr double twoPi = 2.0 * std::numbers::pi;

/// Area, centroid and second moment of area about the centroid (z axis) of a counter-clockwise polygon.
struct AreaMoments {
    double area = 0.0;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    double polarMoment = 0.0;
};

AreaMoments areaMoments(const Polygon2& p)
{
    AreaMoments m;
    double a2 = 0.0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double j = 0.0; // about the origin
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& u = p[i];
        const Eigen::Vector2d& v = p[(i + 1) % p.size()];
        const double w = u.x() * v.y() - v.x() * u.y();
        a2 += w;
        c += w * (u + v);
        j += w * (u.squaredNorm() + u.dot(v) + v.squaredNorm());
    }
    m.area = 0.5 * a2;
    if (m.area > 0.0) {
        m.centroid = c / (3.0 * a2);
        m.polarMoment = j / 12.0 - m.area * m.centroid.squaredNorm();
    }
    return m;
}

double distanceToPolygon(const Polygon2& p, const Eigen::Vector2d& x)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& a = p[i];
        const Eigen::Vector2d d = p[(i + 1) % p.size()] - a;
        const double t = d.squaredNorm() > 0.0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * d - x).norm());
    }
    return best;
}

/// The object as MuJoCo geoms, in the object body's frame (the base frame's axes, origin at the
/// object frame's origin): a primitive where MuJoCo has one of the same section by the plane
/// (circle: sphere; stadium: capsule; ellipse: ellipsoid), otherwise the tessellated outline split into
/// convex pieces, each an extruded mesh. Every piece's polygon (body frame) is kept to pair each
/// contact with the piece it lies on.
struct ObjectGeoms {
    std::vector<std::string> names;
    std::vector<Polygon2> polygons; ///< one per geom, body frame
    AreaMoments moments;            ///< of the whole outline, body frame
};

ObjectGeoms writeObjectGeoms(const Grasp& grasp, const MjcfOptions& options, double halfDepth, MjcfWriter& w)
{
    ObjectGeoms out;
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        return out;
    }
    // The outline frame in the object body's frame: the base frame shifted to the object origin.
    Transform2 frame = outline.frame();
    frame(0, 2) -= grasp.objectPose.x;
    frame(1, 2) -= grasp.objectPose.y;
    Polygon2 polygon = outline.tessellate(options.chordTolerance);
    for (Eigen::Vector2d& v : polygon) {
        v -= Eigen::Vector2d(grasp.objectPose.x, grasp.objectPose.y);
    }
    out.moments = areaMoments(polygon);
    const ObjectShape& s = grasp.objectShape;
    const Eigen::Vector2d centre = frame.topRightCorner<2, 1>();
    const double turn = std::atan2(frame(1, 0), frame(0, 0));
    const std::string name = "object.outline";
    if (s.kind == OutlineKind::Circle) {
        w.geom({{"name", name}, {"type", "sphere"}, {"size", w.list({s.radius})}, {"pos", w.point(centre)}}, "object");
    } else if (s.kind == OutlineKind::Stadium) {
        const Eigen::Vector2d half = frame.topLeftCorner<2, 2>() * Eigen::Vector2d(s.length / 2.0, 0.0);
        w.geom({{"name", name},
                {"type", "capsule"},
                {"size", w.list({s.radius})},
                {"fromto", w.list({centre.x() - half.x(), centre.y() - half.y(), 0.0, centre.x() + half.x(),
                                   centre.y() + half.y(), 0.0})}},
               "object");
    } else if (s.kind == OutlineKind::Ellipse) {
        w.geom({{"name", name},
                {"type", "ellipsoid"},
                {"size", w.list({s.semiAxisX, s.semiAxisY, halfDepth})},
                {"pos", w.point(centre)},
                {"quat", w.zTurn(turn)}},
               "object");
    } else {
        // Any other kind, today's rounded polygon or one added later: its tessellation.
        std::vector<Polygon2> pieces{polygon};
        if (!isConvexPolygon(polygon)) {
            pieces = convexPieces(polygon, 64);
        }
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const std::string piece = "object.pieces[" + std::to_string(k) + "]";
            w.prismMesh(piece, pieces[k], halfDepth);
            w.geom({{"name", piece}, {"type", "mesh"}, {"mesh", piece}}, "object");
            out.names.push_back(piece);
            out.polygons.push_back(pieces[k]);
        }
        return out;
    }
    out.names.push_back(name);
    out.polygons.push_back(polygon);
    return out;
}

/// The object geom a contact at x (body frame) presses on: the nearest piece.
std::size_t nearestPiece(const ObjectGeoms& geoms, const Eigen::Vector2d& x)
{
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < geoms.polygons.size(); ++k) {
        const double d = distanceToPolygon(geoms.polygons[k], x);
        if (d < bestDistance) {
            bestDistance = d;
            best = k;
        }
    }
    return best;
}

/// One finger's masses and the analysed pre-torques, for its bodies and springs.
struct FingerBodies {
    std::vector<double> masses, inertias, armatures, inverseWeights, springReferences, damping;
};

FingerBodies fingerBodies(const Grasp& grasp, const Finger& finger, double halfDepth, const MjcfOptions& options)
{
    FingerBodies b;
    const FingerJacobians jac = fingerJacobians(finger, fromPose(grasp.objectPose)); // tau_a, eq. (27)
    const double period = options.stepsPerPeriod * options.timestep;
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Joint& joint = finger.joints[j];
        const double l = std::max(joint.link.length, tolerances::mjcfSmallestGeom);
        const double t = std::max(joint.link.thickness, tolerances::mjcfSmallestGeom);
        const double m = options.density * l * t * 2.0 * halfDepth;
        b.masses.push_back(m);
        b.inertias.push_back(m * (l * l + t * t) / 12.0);
        // The armature makes the joint's own period at least `period`: s_a / armature = (2 pi / T)^2.
        const double armature = joint.stiffness * std::pow(period / twoPi, 2.0);
        b.armatures.push_back(armature);
        const double own = joint.type == JointType::Revolute ? m * (l * l / 3.0 + t * t / 12.0) : m;
        b.damping.push_back(2.0 * options.jointDampingRatio * std::sqrt(joint.stiffness * (armature + own)));
        // The spring's free value: U_a = 1/2 s_a (q - q0 + tau_a / s_a)^2 (eqs. (6), (7), (27)),
        // MuJoCo's 1/2 stiffness (q - springref)^2.
        b.springReferences.push_back(joint.initialValue -
                                     jac.jointTorques(static_cast<Eigen::Index>(j)) / joint.stiffness);
    }
    b.inverseWeights = linkInverseWeights(finger, b.masses, b.inertias, b.armatures);
    return b;
}

/// The pad of a contact: a sphere of radius 1 / kappa_f for a convex pad, else a thin flat box
/// (a concave pad is not a convex geom, so it is exported flat), in the frame of the body that
/// carries it (the link's joint frame, or the base for a palm contact).
void writePad(const Contact& c, const Transform2& lf, const std::string& name, const std::string& body,
              double halfDepth, double halfWidth, MjcfWriter& w)
{
    // A sphere's section by the plane is its circle, and MuJoCo collides spheres, capsules and
    // boxes with one another in closed form, margin included (its convex solver, used for meshes,
    // ellipsoids and cylinders, only estimates a penetration as deep as a soft contact's margin).
    const Eigen::Vector2d p = lf.topRightCorner<2, 1>();
    const Eigen::Vector2d n = lf.topLeftCorner<2, 1>();
    if (c.kappaFinger > 0.0) {
        const double r = 1.0 / c.kappaFinger;
        w.geom({{"name", name}, {"type", "sphere"}, {"size", w.list({r})}, {"pos", w.point(p - r * n)}}, body, "pad");
        return;
    }
    const double thick = std::max(halfWidth / 4.0, tolerances::mjcfSmallestGeom);
    w.geom({{"name", name},
            {"type", "box"},
            {"size", w.list({thick, halfWidth, halfDepth})},
            {"pos", w.point(p - thick * n)},
            {"quat", w.zTurn(std::atan2(n.y(), n.x()))}},
           body, "pad");
}

/// The loads as dead forces on the object's joints (MuJoCo's gravity would also pull the links,
/// which the analysis takes as massless). The weight's moment about the object origin,
/// (R(theta) c) x m g, enters to first order in theta, which is the order of H^fs.
void writeLoads(const Grasp& grasp, const Eigen::Matrix2d& r0, MjcfWriter& w)
{
    const Eigen::Vector2d weight = grasp.load.mass * grasp.load.gravity;
    const Eigen::Vector2d arm = r0 * grasp.load.centreOfMass;
    const Eigen::Vector2d armTurned(-arm.y(), arm.x());
    auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
    const Eigen::Vector2d external = r0 * grasp.load.externalWrench.head<2>();
    const double moment0 = cross(arm, weight) + grasp.load.externalWrench.z();
    const double momentRate = cross(armTurned, weight);
    w.constantForce("object.load.x", "object.x", weight.x() + external.x(), 0.0);
    w.constantForce("object.load.y", "object.y", weight.y() + external.y(), 0.0);
    w.constantForce("object.load.theta", "object.theta", moment0 - momentRate * grasp.objectPose.theta, momentRate);
}

} // namespace

std::vector<double> linkInverseWeights(const Finger& finger, const std::vector<double>& masses,
                                       const std::vector<double>& inertias, const std::vector<double>& armatures)
{
    const FingerFrames f = fingerFrames(finger);
    const int n = static_cast<int>(finger.joints.size());
    // Planar Jacobians of each link's centre of mass (x, y) and turn, by the joints before it.
    std::vector<Eigen::MatrixXd> jc(static_cast<std::size_t>(n), Eigen::MatrixXd::Zero(2, n));
    std::vector<Eigen::RowVectorXd> jw(static_cast<std::size_t>(n), Eigen::RowVectorXd::Zero(n));
    for (int k = 0; k < n; ++k) {
        const Transform2& a = f.joints[static_cast<std::size_t>(k)];
        const Eigen::Vector2d com =
            (a * Eigen::Vector3d(finger.joints[static_cast<std::size_t>(k)].link.length / 2.0, 0.0, 1.0)).head<2>();
        for (int j = 0; j <= k; ++j) {
            const Transform2& aj = f.joints[static_cast<std::size_t>(j)];
            if (finger.joints[static_cast<std::size_t>(j)].type == JointType::Revolute) {
                const Eigen::Vector2d r = com - aj.topRightCorner<2, 1>();
                jc[static_cast<std::size_t>(k)].col(j) = Eigen::Vector2d(-r.y(), r.x());
                jw[static_cast<std::size_t>(k)](j) = 1.0;
            } else {
                jc[static_cast<std::size_t>(k)].col(j) = aj.topLeftCorner<2, 1>();
            }
        }
    }
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) {
        const std::size_t ks = static_cast<std::size_t>(k);
        m += masses[ks] * jc[ks].transpose() * jc[ks] + inertias[ks] * jw[ks].transpose() * jw[ks];
        m(k, k) += armatures[ks];
    }
    const Eigen::LDLT<Eigen::MatrixXd> solve(m);
    std::vector<double> out;
    for (int k = 0; k < n; ++k) {
        const Eigen::MatrixXd& j = jc[static_cast<std::size_t>(k)];
        out.push_back((j * solve.solve(j.transpose())).trace() / 3.0); // MuJoCo: the trace over x, y, z, / 3
    }
    return out;
}

namespace {

/// exportMjcf with the forces as given.
MjcfModel exportGivenForces(const Grasp& grasp, const MjcfOptions& options)
{
    MjcfModel model;
    const ObjectOutline outline(grasp);
    const double halfDepth =
        0.5 * (options.depth > 0.0 ? options.depth : (outline.empty() ? 0.02 : outline.boundingRadius()));
    MjcfWriter w(grasp.name, options.timestep);

    // The object: its geoms first (their area gives a mass when the grasp has none).
    const ObjectGeoms object = writeObjectGeoms(grasp, options, halfDepth, w);
    const double area = object.moments.area > 0.0 ? object.moments.area : std::pow(2.0 * halfDepth, 2.0);
    model.objectMass = grasp.load.mass > 0.0 ? grasp.load.mass : options.density * area * 2.0 * halfDepth;
    const Eigen::Matrix2d r0 = fromPose(grasp.objectPose).topLeftCorner<2, 2>();
    const bool hasCentre = grasp.load.mass > 0.0;
    model.centreOfMass =
        hasCentre ? grasp.load.centreOfMass : Eigen::Vector2d(r0.transpose() * object.moments.centroid);
    const double polar =
        object.moments.area > 0.0 ? object.moments.polarMoment / object.moments.area : std::pow(halfDepth, 2.0) / 2.0;
    model.objectInertia = model.objectMass * polar;
    const double objectWeight = 2.0 / (3.0 * model.objectMass); // MuJoCo's invweight0: (1/m + 1/m + 0) / 3

    // The fingers.
    double stiffnessSum = 0.0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        const int fi = static_cast<int>(i);
        const FingerBodies b = fingerBodies(grasp, finger, halfDepth, options);
        model.springReferences.push_back(b.springReferences);
        const FingerFrames frames = fingerFrames(finger);
        auto addContact = [&](const Contact& c, int joint, int k, const Transform2& lfInBody,
                              const Transform2& lfInBase, const std::string& body, double weight) {
            MjcfContact mc;
            mc.ref = {fi, joint, k};
            mc.pair = contactPath(fi, joint, k);
            mc.padGeom = mc.pair;
            const Eigen::Vector2d atObject =
                lfInBase.topRightCorner<2, 1>() - Eigen::Vector2d(grasp.objectPose.x, grasp.objectPose.y);
            mc.objectGeom = object.names.empty() ? "" : object.names[nearestPiece(object, atObject)];
            // Sliding: frictionless; rolling and sticking: friction along the surfaces (condim 3). MuJoCo
            // lets a sticking contact roll (docs/simulation.md: its rolling friction, condim 6, let
            // the sticking pinch under gravity slip out in MuJoCo 2.2.2).
            mc.condim = c.model == ContactModel::Sliding ? 1 : 3;
            mc.inverseWeight = weight + objectWeight;
            mc.rigidNormal = c.rigid[0];
            // A rigid normal axis: a stiff stand-in whose period is stepsPerPeriod / 4 steps.
            const double stiff =
                std::pow(4.0 * twoPi / (options.stepsPerPeriod * options.timestep), 2.0) / mc.inverseWeight;
            mc.normalStiffness = c.rigid[0] ? stiff : c.surfaceStiffness(0, 0);
            if (!(mc.normalStiffness > 0.0) || !std::isfinite(mc.normalStiffness) || !std::isfinite(c.normalForce)) {
                throw std::invalid_argument(mc.pair +
                                            ": surface_stiffness.x must be a finite number > 0 and "
                                            "normal_force finite, got " +
                                            std::to_string(mc.normalStiffness) + " N/m and " +
                                            std::to_string(c.normalForce) + " N");
            }
            mc.normalForce = c.normalForce;
            mc.margin = c.normalForce / mc.normalStiffness;
            mc.flatPad = c.kappaFinger < 0.0;
            writePad(c, lfInBody, mc.padGeom, body, halfDepth,
                     std::max(outline.boundingRadius(), tolerances::mjcfSmallestObject), w);
            stiffnessSum += mc.normalStiffness;
            model.contacts.push_back(mc);
        };
        const std::string base = fingerPath(fi) + ".base";
        w.openBody(base, fromPose(finger.base));
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            addContact(finger.baseContacts[k], -1, static_cast<int>(k), contactFrameOnLink(finger.baseContacts[k]),
                       frames.baseContacts[k], base, 0.0);
        }
        Transform2 parent = frames.base;
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const Joint& joint = finger.joints[j];
            const std::string body = jointPath(fi, static_cast<int>(j));
            w.openBody(body, rigidInverse(parent) * frames.joints[j]);
            MjcfWriter::JointSpec spec;
            spec.name = body;
            spec.slide = joint.type == JointType::Prismatic;
            spec.axis = Eigen::Vector2d::UnitX();
            spec.reference = joint.initialValue;
            spec.stiffness = joint.stiffness;
            spec.springReference = b.springReferences[j];
            spec.damping = b.damping[j];
            spec.armature = b.armatures[j];
            w.joint(spec);
            w.inertial(Eigen::Vector2d(joint.link.length / 2.0, 0.0), b.masses[j], b.inertias[j], halfDepth);
            w.linkBox(body + ".box", joint.link.length, joint.link.thickness, halfDepth);
            for (std::size_t k = 0; k < joint.link.contacts.size(); ++k) {
                addContact(joint.link.contacts[k], static_cast<int>(j), static_cast<int>(k),
                           contactFrameOnLink(joint.link.contacts[k]), frames.linkContacts[j][k], body,
                           b.inverseWeights[j]);
            }
            parent = frames.joints[j];
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            w.closeBody();
        }
        w.closeBody();
    }

    // The object body: on slide x, slide y (base axes) and a hinge at the object origin, all
    // measured from the base frame, so that qpos is (x, y, theta) of the object pose.
    const double kTranslation = std::max(stiffnessSum, 1.0);
    const double rb = std::max(outline.boundingRadius(), tolerances::mjcfSmallestObject);
    w.object(grasp.objectPose, r0 * model.centreOfMass, model.objectMass, model.objectInertia, halfDepth,
             2.0 * options.objectDampingRatio * std::sqrt(kTranslation * model.objectMass),
             2.0 * options.objectDampingRatio * std::sqrt(kTranslation * rb * rb * model.objectInertia));

    // Contacts: one pair per analysed contact; MuJoCo's soft contact in its direct form
    // (solref = -k, -b) gives a force k r / ((1 - d) A) for a penetration r past the margin (A the
    // pair's inverse weight), so k = S (1 - d) A gives the normal stiffness S, and the margin
    // f / S the analysed normal force at the drawn pose, where the surfaces touch.
    const double d = options.impedance;
    for (const MjcfContact& mc : model.contacts) {
        const Contact& c = mc.ref.joint < 0 ? grasp.fingers[static_cast<std::size_t>(mc.ref.finger)]
                                                  .baseContacts[static_cast<std::size_t>(mc.ref.contact)]
                                            : grasp.fingers[static_cast<std::size_t>(mc.ref.finger)]
                                                  .joints[static_cast<std::size_t>(mc.ref.joint)]
                                                  .link.contacts[static_cast<std::size_t>(mc.ref.contact)];
        const double damping = 2.0 * options.contactDampingRatio * std::sqrt(mc.normalStiffness / mc.inverseWeight);
        MjcfWriter::PairSpec pair;
        pair.name = mc.pair;
        pair.geom1 = mc.padGeom;
        pair.geom2 = mc.objectGeom;
        pair.condim = mc.condim;
        pair.friction = c.friction > 0.0 ? c.friction : 10.0;
        pair.stiffness = mc.normalStiffness * (1.0 - d) * mc.inverseWeight;
        pair.damping = damping * (1.0 - d) * mc.inverseWeight;
        pair.impedance = d;
        pair.margin = mc.margin;
        if (!mc.objectGeom.empty()) {
            w.pair(pair);
        }
    }

    writeLoads(grasp, r0, w);

    model.xml = w.finish();
    if (object.names.empty()) {
        model.notes.push_back("the object has no outline: no contact pair is written");
    }
    for (const MjcfContact& mc : model.contacts) {
        if (mc.flatPad) {
            model.notes.push_back(mc.pair + ": a concave pad (kappa_f < 0) is exported flat");
        }
        if (mc.rigidNormal) {
            model.notes.push_back(mc.pair + ": a rigid normal axis is exported as a stiff spring");
        }
    }
    return model;
}

} // namespace

MjcfModel exportMjcf(const Grasp& grasp, const MjcfOptions& options)
{
    std::optional<Grasp> computed; // an actuated finger's forces are computed
    return exportGivenForces(graspWithActualForces(grasp, computed), options);
}

} // namespace prehensile
