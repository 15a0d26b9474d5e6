#pragma once

#include "model/Grasp.h"

#include <QString>

namespace prehensile::widgets {

/// Built-in grasps and the default parts the editor adds.
class ExampleGrasps {
public:
    /// The paper's Section 6 grasp, built from its stated geometry (used when
    /// projects/paper-example.grasp.json cannot be found).
    static Grasp paperExample();
    /// What File > New opens: a closed, balanced, stable two-finger grasp around a stadium (the
    /// paper's geometry, closed by closeHand so that every contact is exactly on the outline,
    /// kappa_o following it), untitled.
    static Grasp newGrasp();
    /// A contact with the paper's parameters, at `position` on a link `surfaceOffset` from its axis.
    static Contact defaultContact(double position, double surfaceOffset, Side side);
    /// A revolute joint with the paper's stiffness and a link of `length`.
    static Joint defaultJoint(double length);
    /// A finger of two revolute links with one contact each.
    static Finger defaultFinger(const std::string& name, const Pose2& base);
    /// The directory of the example projects, found relative to the executable (installed or in
    /// the build tree) or given by PREHENSILE_PROJECTS.
    static QString projectsDirectory();
};

} // namespace prehensile::widgets
