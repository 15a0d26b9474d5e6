#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

namespace prehensile::test {

/// The grasp field a sensitivity is taken with respect to.
inline double& parameterRef(Grasp& g, const Sensitivity& s)
{
    if (s.kind == ParameterKind::SynergyStiffness) {
        return g.synergies.stiffness[static_cast<std::size_t>(s.index)];
    }
    Finger& f = g.fingers[static_cast<std::size_t>(s.finger)];
    if (s.kind == ParameterKind::JointStiffness) {
        return f.joints[static_cast<std::size_t>(s.joint)].stiffness;
    }
    if (s.kind == ParameterKind::TendonStiffness) {
        return f.tendons[static_cast<std::size_t>(s.index)].stiffness;
    }
    if (s.kind == ParameterKind::JointCoupling) {
        // one entry; a test moves its mirror too (movePairedEntry)
        return f.jointStiffness[static_cast<std::size_t>(s.joint)][static_cast<std::size_t>(s.index)];
    }
    Contact& c = s.joint < 0
                     ? f.baseContacts[static_cast<std::size_t>(s.contact)]
                     : f.joints[static_cast<std::size_t>(s.joint)].link.contacts[static_cast<std::size_t>(s.contact)];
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
    return c.kappaObject;
}

} // namespace prehensile::test
