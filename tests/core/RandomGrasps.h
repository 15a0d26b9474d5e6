#pragma once

#include "model/Grasp.h"

#include <Eigen/Dense>
#include <numbers>
#include <random>

namespace prehensile::test {

/// What a random grasp must contain, so that the seeded set covers every feature.
struct RandomGraspSpec {
    int minFingers = 1;
    int maxFingers = 4;
    int maxJoints = 5;
    double prismaticShare = 0.3;
};

/// A random but well-posed grasp: revolute and prismatic joints, convex, flat and concave
/// surfaces (kappa_o + kappa_f > 0), tilted normals, full S_p, links without contact and with
/// two contacts, palm contacts. Forces are not balanced (H^fs does not need it).
inline Grasp randomGrasp(std::uint32_t seed, const RandomGraspSpec& spec = {})
{
    std::mt19937 rng(seed);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&rng](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    auto curvatures = [&](Contact& c) {
        switch (pick(0, 4)) {
        case 0: // flat link surface
            c.kappaFinger = 0.0;
            c.kappaObject = uni(20.0, 200.0);
            break;
        case 1: // flat object
            c.kappaFinger = uni(20.0, 300.0);
            c.kappaObject = 0.0;
            break;
        case 2: // concave object on a convex link
            c.kappaFinger = uni(100.0, 300.0);
            c.kappaObject = -uni(10.0, 0.6 * c.kappaFinger);
            break;
        case 3: // concave link on a convex object
            c.kappaObject = uni(100.0, 300.0);
            c.kappaFinger = -uni(10.0, 0.6 * c.kappaObject);
            break;
        default:
            c.kappaFinger = uni(20.0, 300.0);
            c.kappaObject = uni(20.0, 300.0);
            break;
        }
    };
    auto randomContact = [&](double linkLength) {
        Contact c;
        c.position = uni(0.1, 0.9) * linkLength;
        c.side = pick(0, 1) == 0 ? Side::Left : Side::Right;
        c.surfaceOffset = uni(0.0, 0.008);
        c.normalTilt = pick(0, 2) == 0 ? 0.0 : uni(-0.5, 0.5);
        curvatures(c);
        Eigen::Matrix3d a;
        for (int e = 0; e < 9; ++e) {
            a(e / 3, e % 3) = uni(-1.0, 1.0);
        }
        Eigen::Matrix3d spd = Eigen::Vector3d(uni(100, 2000), uni(100, 2000), uni(0.5, 20)).asDiagonal();
        if (pick(0, 1) == 1) { // full S_p: add a symmetric positive semi-definite coupling
            Eigen::Matrix3d scale = Eigen::Vector3d(10.0, 10.0, 0.5).asDiagonal();
            spd += scale * (a * a.transpose()) * scale;
        }
        c.surfaceStiffness = spd;
        c.normalForce = uni(0.3, 5.0);
        return c;
    };

    Grasp g;
    g.name = "random " + std::to_string(seed);
    g.objectPose = {uni(-0.02, 0.02), uni(0.01, 0.05), uni(-1.0, 1.0)};
    const int fingers = pick(spec.minFingers, spec.maxFingers);
    for (int i = 0; i < fingers; ++i) {
        Finger f;
        f.name = "f" + std::to_string(i);
        f.base = {uni(-0.04, 0.04), uni(-0.01, 0.01), uni(-std::numbers::pi, std::numbers::pi)};
        const bool palmOnly = pick(0, 5) == 0;
        const int joints = palmOnly ? 0 : pick(1, spec.maxJoints);
        const int palmContacts = palmOnly ? pick(1, 2) : pick(0, 4) == 0 ? 1 : 0;
        for (int k = 0; k < palmContacts; ++k) {
            f.baseContacts.push_back(randomContact(0.03));
        }
        for (int j = 0; j < joints; ++j) {
            Joint joint;
            joint.type = uni(0.0, 1.0) < spec.prismaticShare ? JointType::Prismatic : JointType::Revolute;
            joint.offsetAngle = pick(0, 1) == 0 ? 0.0 : uni(-1.0, 1.0);
            joint.initialValue = joint.type == JointType::Revolute ? uni(-1.5, 1.5) : uni(-0.01, 0.02);
            joint.stiffness = joint.type == JointType::Revolute ? uni(0.05, 20.0) : uni(200.0, 5000.0);
            joint.link.length = uni(0.01, 0.05);
            joint.link.thickness = 0.006;
            const int contacts = pick(0, 5) == 0 ? 0 : pick(0, 3) == 0 ? 2 : 1;
            for (int k = 0; k < contacts; ++k) {
                joint.link.contacts.push_back(randomContact(joint.link.length));
            }
            f.joints.push_back(joint);
        }
        g.fingers.push_back(f);
    }
    // A grasp must touch the object somewhere.
    if (g.fingers.front().joints.empty()) {
        if (g.fingers.front().baseContacts.empty()) {
            g.fingers.front().baseContacts.push_back(randomContact(0.03));
        }
    } else if (g.fingers.front().joints.back().link.contacts.empty()) {
        g.fingers.front().joints.back().link.contacts.push_back(
            randomContact(g.fingers.front().joints.back().link.length));
    }
    return g;
}

} // namespace prehensile::test
