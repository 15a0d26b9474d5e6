#include "geometry/Kinematics.h"

#include <numbers>

namespace prehensile {

namespace {

/// A_r(sign pi / 2 + tilt) with a tilt of zero known only at run time: the same sine and cosine
/// calls as rotation() makes for an untilted contact, so the cached turn is that one to the bit.
Transform2 untiltedTurn(double sign)
{
    volatile double tilt = 0.0; // not folded at compile time, where the rounding could differ
    return rotation(sign * std::numbers::pi / 2.0 + tilt);
}

} // namespace

Transform2 contactFrameOnLink(const Contact& contact)
{
    const double sign = contact.side == Side::Left ? 1.0 : -1.0;
    if (contact.normalTilt == 0.0) {
        // Most contacts have an untilted normal: its quarter turn once per process, not a sine and
        // cosine per contact on every analysis.
        static const Transform2 left = untiltedTurn(1.0);
        static const Transform2 right = untiltedTurn(-1.0);
        Transform2 a = contact.side == Side::Left ? left : right;
        a(0, 2) = contact.position;
        a(1, 2) = sign * contact.surfaceOffset;
        return a;
    }
    const double angle = sign * std::numbers::pi / 2.0 + contact.normalTilt;
    return translationRotation(contact.position, sign * contact.surfaceOffset, angle);
}

Transform2 jointFrame(const Transform2& parentFrameEnd, const Joint& joint, double q)
{
    // Most joints have no offset: A_r(0) is the identity, and skipping it spares a sine and cosine
    // per joint on every analysis.
    const Transform2 placed =
        joint.offsetAngle == 0.0 ? parentFrameEnd : Transform2(parentFrameEnd * rotation(joint.offsetAngle));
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
