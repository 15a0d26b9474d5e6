#include "equilibrium/ContactWrenches.h"

#include "geometry/PlacedContacts.h"
#include "mechanics/ContactJacobian.h"

namespace prehensile {

ContactWrenches contactWrenches(const Grasp& grasp)
{
    ContactWrenches out;
    const Transform2 objectPose = fromPose(grasp.objectPose);
    std::vector<Eigen::Vector3d> columns;
    std::vector<double> forces;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const FingerJacobians jac = fingerJacobians(grasp.fingers[i], objectPose);
        for (const ContactJacobian& cj : jac.contacts) {
            // G_i += f_x * (first row of the eps columns), f_x = -normalForce, eq. (29).
            const int joints = cj.ref.joint + 1;
            Eigen::Vector3d g;
            for (int e = 0; e < 3; ++e) {
                g(e) = -cj.twists(0, joints + e);
                out.tangentialWrench(e) -= cj.tangentialForce * cj.twists(1, joints + e); // f_y = -f_t
            }
            ContactRef ref = cj.ref;
            ref.finger = static_cast<int>(i);
            out.contacts.push_back(ref);
            columns.push_back(g);
            forces.push_back(cj.normalForce);
        }
    }
    const int n = static_cast<int>(columns.size());
    out.unit.resize(3, n);
    out.normalForces.resize(n);
    for (int c = 0; c < n; ++c) {
        out.unit.col(c) = columns[static_cast<std::size_t>(c)];
        out.normalForces(c) = forces[static_cast<std::size_t>(c)];
    }
    return out;
}

Grasp withNormalForces(const Grasp& grasp, const std::vector<ContactRef>& contacts, const Eigen::VectorXd& forces)
{
    Grasp out = grasp;
    for (std::size_t c = 0; c < contacts.size() && static_cast<Eigen::Index>(c) < forces.size(); ++c) {
        if (Contact* contact = contactAt(out, contacts[c])) {
            contact->normalForce = forces(static_cast<Eigen::Index>(c));
        }
    }
    return out;
}

} // namespace prehensile
