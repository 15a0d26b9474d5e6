#pragma once
// The grasp as a MuJoCo model (MJCF, docs/simulation.md): the fingers as chains of hinge and
// slide joints whose springs carry the analysed pre-torques, the object on a planar joint, and one
// contact pair per analysed contact whose soft-contact parameters give S_p's normal stiffness and
// the contact's normal force at the drawn pose. Writing MJCF needs no MuJoCo: the text is built
// here; the MuJoCo check (tests/simulation) loads it.

#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile {

/// Choices of the exported model that the grasp does not fix (docs/simulation.md).
struct MjcfOptions {
    double timestep = 2.5e-4; ///< s
    /// Thickness of the extruded planar model (z), m; 0: the object's bounding radius.
    double depth = 0.0;
    /// Density of the object (when it has no mass) and of the links, kg/m^3: the analysis is
    /// quasi-static, so masses only shape the motion, never the equilibrium or its stiffness.
    double density = 1000.0;
    /// Impedance d of every contact (MuJoCo's solimp with dmin = dmax = d: constant, so that the
    /// contact force is linear in the penetration).
    double impedance = 0.9;
    /// Damping ratios: of each contact's normal spring, of each joint spring, and of the object's
    /// planar joints (against the sum of its contacts' normal stiffness). Light, so that a push
    /// shows the grasp's own stiffness.
    double contactDampingRatio = 0.2;
    double jointDampingRatio = 0.2;
    double objectDampingRatio = 0.1;
    /// Shortest period of a joint's own oscillation, in time steps: the joint's armature (rotor
    /// inertia, which changes no equilibrium) is raised to reach it.
    double stepsPerPeriod = 40.0;
    /// Chord tolerance of the outlines MuJoCo has no primitive for (tessellated, then split into
    /// convex pieces), m.
    double chordTolerance = 1e-7;
};

/// What one analysed contact became in the model.
struct MjcfContact {
    ContactRef ref;
    std::string pair;           ///< the contact pair's name ("fingers[0].joints[1].contacts[0]")
    std::string padGeom;        ///< the pad's geom
    std::string objectGeom;     ///< the object geom it is paired with
    int condim = 1;             ///< 1 sliding, 3 rolling or sticking
    double normalStiffness = 0; ///< the normal stiffness it was given, N/m (S_p(x, x), or the rigid stand-in)
    double inverseWeight = 0;   ///< MuJoCo's translational inverse weight of the pair's two bodies, 1/kg
    double margin = 0;          ///< normal force / normal stiffness, m
    double normalForce = 0;     ///< N
    bool rigidNormal = false;   ///< S_p's normal axis is rigid: a stiff stand-in (docs/simulation.md)
    bool flatPad = false;       ///< a concave pad exported flat (kappa_f < 0 is not a convex geom)
};

/// The exported model: the MJCF text and what it holds.
struct MjcfModel {
    std::string xml;
    std::vector<MjcfContact> contacts;
    double objectMass = 0.0;                                ///< kg
    double objectInertia = 0.0;                             ///< about the centre of mass, kg m^2
    Eigen::Vector2d centreOfMass = Eigen::Vector2d::Zero(); ///< object frame, m
    std::vector<std::vector<double>> springReferences;      ///< [finger][joint]: q0 - tau_a / s_a
    std::vector<std::string> notes;                         ///< what the model does not carry exactly
};

/// The grasp as MJCF, for a grasp the loader accepts. A contact whose normal stiffness is not a
/// finite number > 0 (or whose normal force is not finite) throws std::invalid_argument naming the
/// contact and the values.
MjcfModel exportMjcf(const Grasp& grasp, const MjcfOptions& options = {});

/// MuJoCo's body_invweight0 for the translation of each finger's links (the trace of
/// J M^-1 J^T over the three axes, divided by 3, at the drawn pose), [joint]: the exporter needs
/// it to turn S_p's normal stiffness into MuJoCo's soft-contact parameters.
std::vector<double> linkInverseWeights(const Finger& finger, const std::vector<double>& masses,
                                       const std::vector<double>& inertias, const std::vector<double>& armatures);

} // namespace prehensile
