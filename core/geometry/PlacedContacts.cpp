#include "geometry/PlacedContacts.h"

#include "geometry/Kinematics.h"

namespace prehensile {

std::vector<PlacedContact> placedContacts(const Grasp& grasp)
{
    std::vector<PlacedContact> out;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        const FingerFrames frames = fingerFrames(finger);
        const int fi = static_cast<int>(i);
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            out.push_back(
                {{fi, -1, static_cast<int>(k)}, &finger.baseContacts[k], frames.base, frames.baseContacts[k]});
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const auto& contacts = finger.joints[j].link.contacts;
            for (std::size_t k = 0; k < contacts.size(); ++k) {
                out.push_back({{fi, static_cast<int>(j), static_cast<int>(k)},
                               &contacts[k],
                               frames.joints[j],
                               frames.linkContacts[j][k]});
            }
        }
    }
    return out;
}

const Contact* contactAt(const Grasp& grasp, const ContactRef& ref)
{
    if (ref.finger < 0 || ref.finger >= static_cast<int>(grasp.fingers.size()) || ref.contact < 0) {
        return nullptr;
    }
    const Finger& finger = grasp.fingers[static_cast<std::size_t>(ref.finger)];
    if (ref.joint >= static_cast<int>(finger.joints.size()) || ref.joint < -1) {
        return nullptr;
    }
    const std::vector<Contact>& contacts =
        ref.joint < 0 ? finger.baseContacts : finger.joints[static_cast<std::size_t>(ref.joint)].link.contacts;
    return ref.contact < static_cast<int>(contacts.size()) ? &contacts[static_cast<std::size_t>(ref.contact)] : nullptr;
}

Contact* contactAt(Grasp& grasp, const ContactRef& ref)
{
    return const_cast<Contact*>(contactAt(static_cast<const Grasp&>(grasp), ref));
}

} // namespace prehensile
