#include "mechanics/GraspPlacement.h"

#include <numbers>

namespace prehensile {

GraspPlacement placeGrasp(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d)
{
    GraspPlacement out;
    out.eps = eps;
    const Transform2 objectPose = fromPose(grasp.objectPose);
    out.object = objectPose * translationRotation(eps.x(), eps.y(), eps.z());
    const Transform2 objectInverse = rigidInverse(objectPose);
    const Transform2 flip = rotation(std::numbers::pi);
    out.fingers.resize(grasp.fingers.size());
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        const FingerDisplacement& fd = d.at(i);
        FingerPlacement& fp = out.fingers[i];
        const FingerFrames drawn = fingerFrames(finger);
        fp.frames = fingerFrames(finger, fd.beta.size() > 0 ? fd.beta.data() : nullptr);
        fp.jointValues.resize(static_cast<Eigen::Index>(finger.joints.size()));
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            fp.jointValues(static_cast<Eigen::Index>(j)) =
                finger.joints[j].initialValue + fd.beta(static_cast<Eigen::Index>(j));
        }
        int c = 0;
        auto place = [&](const Contact& contact, int joint, int k, const Transform2& lfDrawn, const Transform2& lfNow) {
            ContactPlacement cp;
            cp.ref = {static_cast<int>(i), joint, k};
            cp.alphaObject = fd.alpha(2 * c);
            cp.alphaFinger = fd.alpha(2 * c + 1);
            cp.fingerFrame = lfNow * surfaceSlide(contact.kappaFinger, cp.alphaFinger);
            // ^oA_Lo from the drawn configuration, eq. (16), carried by the object.
            cp.objectFrame =
                out.object * (objectInverse * lfDrawn * flip) * surfaceSlide(contact.kappaObject, cp.alphaObject);
            fp.contacts.push_back(cp);
            ++c;
        };
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            place(finger.baseContacts[k], -1, static_cast<int>(k), drawn.baseContacts[k], fp.frames.baseContacts[k]);
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const auto& contacts = finger.joints[j].link.contacts;
            for (std::size_t k = 0; k < contacts.size(); ++k) {
                place(contacts[k], static_cast<int>(j), static_cast<int>(k), drawn.linkContacts[j][k],
                      fp.frames.linkContacts[j][k]);
            }
        }
    }
    return out;
}

} // namespace prehensile
