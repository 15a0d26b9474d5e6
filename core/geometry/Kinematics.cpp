#include "geometry/Kinematics.h"

#include <numbers>

namespace prehensile {

Transform2 contactFrameOnLink(const Contact& contact)
{
    const double sign = contact.side == Side::Left ? 1.0 : -1.0;
    const double angle = sign * std::numbers::pi / 2.0 + contact.normalTilt;
    return translationRotation(contact.position, sign * contact.surfaceOffset, angle);
}

Transform2 jointFrame(const Transform2& parentFrameEnd, const Joint& joint, double q)
{
    const Transform2 placed = parentFrameEnd * rotation(joint.offsetAngle);
    if (joint.type == JointType::Revolute) {
        return placed * rotation(q);
    }
    return placed * translation(Eigen::Vector2d(q, 0.0));
}

FingerFrames fingerFrames(const Finger& finger, const double* delta)
{
    FingerFrames frames;
    frames.base = fromPose(finger.base);
    frames.baseContacts.reserve(finger.baseContacts.size());
    for (const Contact& c : finger.baseContacts) {
        frames.baseContacts.push_back(frames.base * contactFrameOnLink(c));
    }
    frames.joints.reserve(finger.joints.size());
    frames.linkContacts.resize(finger.joints.size());
    Transform2 end = frames.base;
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Joint& joint = finger.joints[j];
        const double q = joint.initialValue + (delta != nullptr ? delta[j] : 0.0);
        const Transform2 frame = jointFrame(end, joint, q);
        frames.joints.push_back(frame);
        frames.linkContacts[j].reserve(joint.link.contacts.size());
        for (const Contact& c : joint.link.contacts) {
            frames.linkContacts[j].push_back(frame * contactFrameOnLink(c));
        }
        end = frame * translation(Eigen::Vector2d(joint.link.length, 0.0));
    }
    return frames;
}

Transform2 objectContactFrame(const Transform2& fingerContactFrame)
{
    return fingerContactFrame * rotation(std::numbers::pi);
}

} // namespace prehensile
