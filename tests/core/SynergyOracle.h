#pragma once

// The references for hands with synergies (model/Synergies.h): random synergies, the explicit total
// energy's Hessian in (eps, every finger's w, dz) by central differences, and SynGrasp's published
// stiffness K = G (Kc^-1 + J Kq^-1 J^T + J S Kz^-1 S^T J^T)^-1 G^T written out independently.

#include "EnergyOracle.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/Energy.h"
#include "model/Grasp.h"
#include "model/JointCoupling.h"

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace prehensile::test {

/// Random synergies for g: 1 to min(3, joints) columns of S (entries in rad per unit z, or m for a
/// prismatic joint), full column rank almost surely, k_z around the joints' own stiffness, one in
/// `rigidShare` rigid.
inline void addRandomSynergies(Grasp& g, std::uint32_t seed, double rigidShare = 0.25)
{
    std::mt19937 rng(seed * 104729u + 3u);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    std::vector<const Joint*> joints;
    double mean = 0.0;
    for (const Finger& f : g.fingers) {
        for (const Joint& j : f.joints) {
            joints.push_back(&j);
            mean += j.type == JointType::Revolute ? j.stiffness : j.stiffness * 1e-4;
        }
    }
    if (joints.empty()) {
        return;
    }
    mean /= static_cast<double>(joints.size());
    const int columns = std::min<int>(3, static_cast<int>(joints.size()));
    const int count = std::uniform_int_distribution<int>(1, columns)(rng);
    g.synergies.matrix.assign(joints.size(), std::vector<double>(static_cast<std::size_t>(count)));
    for (std::size_t r = 0; r < joints.size(); ++r) {
        for (int k = 0; k < count; ++k) {
            const double scale = joints[r]->type == JointType::Revolute ? 1.0 : 0.01;
            g.synergies.matrix[r][static_cast<std::size_t>(k)] = scale * uni(-1.0, 1.0);
        }
    }
    g.synergies.stiffness.clear();
    for (int k = 0; k < count; ++k) {
        g.synergies.stiffness.push_back(uni(0.0, 1.0) < rigidShare ? rigidSynergy : mean * uni(0.05, 5.0));
    }
}

/// The flexible synergies' indices (the coordinates dz of the energy).
inline std::vector<int> flexibleColumns(const Grasp& g)
{
    std::vector<int> out;
    for (std::size_t k = 0; k < g.synergies.count(); ++k) {
        if (!isRigidSynergy(g.synergies.stiffness[k])) {
            out.push_back(static_cast<int>(k));
        }
    }
    return out;
}

struct HandOracle {
    Eigen::MatrixXd u;        ///< the Hessian of the total energy in (eps, w_0, ..., w_F-1, dz_flexible)
    Eigen::VectorXd gradient; ///< its gradient at 0
    Eigen::Matrix3d h;        ///< the Schur complement onto eps: H^fs
};

/// The total energy (graspEnergy with dz) differentiated by central differences. Its Hessian has
/// no block between two fingers (each finger's energy holds its own w), so it is taken finger by
/// finger over (eps, w_i, dz), and over dz alone for the synergy springs: the same differences
/// of the same explicit energy, a fraction of the evaluations.
inline HandOracle handOracle(const Grasp& g, double step = 3e-5)
{
    const std::vector<int> flexible = flexibleColumns(g);
    const int nz = static_cast<int>(flexible.size());
    const std::size_t fingers = g.fingers.size();
    std::vector<int> offsets(fingers);
    int total = 3;
    for (std::size_t i = 0; i < fingers; ++i) {
        offsets[i] = total;
        total += alphaCount(g.fingers[i]) + static_cast<int>(g.fingers[i].joints.size());
    }
    const int zAt = total;
    total += nz;
    const auto dzOf = [&](const Eigen::VectorXd& v) {
        Eigen::VectorXd dz = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(g.synergies.count()));
        for (int k = 0; k < nz; ++k) {
            dz(flexible[static_cast<std::size_t>(k)]) = v(k);
        }
        return dz;
    };
    HandOracle o;
    o.u = Eigen::MatrixXd::Zero(total, total);
    o.gradient = Eigen::VectorXd::Zero(total);
    for (std::size_t i = 0; i < fingers; ++i) {
        const int na = alphaCount(g.fingers[i]);
        const int nb = static_cast<int>(g.fingers[i].joints.size());
        const int w = na + nb;
        // finger i's U_iq with the references S_i dz: the only part of the energy that holds w_i
        const int row = handJointRow(g, static_cast<int>(i), 0);
        const auto u = [&, i, na, nb, w, row](const Eigen::VectorXd& z) {
            const Eigen::VectorXd dz = dzOf(z.segment(3 + w, nz));
            Eigen::VectorXd reference = Eigen::VectorXd::Zero(nb);
            for (int a = 0; a < nb; ++a) {
                for (std::size_t k = 0; k < g.synergies.count(); ++k) {
                    reference(a) +=
                        g.synergies.matrix[static_cast<std::size_t>(row + a)][k] * dz(static_cast<Eigen::Index>(k));
                }
            }
            return fingerEnergy(g, static_cast<int>(i), z.head<3>(), z.segment(3, na), z.segment(3 + na, nb),
                                reference);
        };
        const int n = 3 + w + nz;
        const Eigen::MatrixXd hs = hessianFD(u, n, step);
        const Eigen::VectorXd gr = gradientFD(u, n, step);
        std::vector<int> map(static_cast<std::size_t>(n));
        for (int a = 0; a < n; ++a) {
            map[static_cast<std::size_t>(a)] = a < 3 ? a : a < 3 + w ? offsets[i] + a - 3 : zAt + a - 3 - w;
        }
        for (int a = 0; a < n; ++a) {
            for (int b = 0; b < n; ++b) {
                const bool shared = (a < 3 || a >= 3 + w) && (b < 3 || b >= 3 + w);
                if (!shared) { // finger i's own rows: its w against everything
                    o.u(map[static_cast<std::size_t>(a)], map[static_cast<std::size_t>(b)]) = hs(a, b);
                }
            }
            if (a >= 3 && a < 3 + w) {
                o.gradient(map[static_cast<std::size_t>(a)]) = gr(a);
            }
        }
    }
    // the (eps, dz) block once, from the whole energy at w = 0
    const auto shared = [&](const Eigen::VectorXd& z) {
        return graspEnergy(g, z.head<3>(), zeroDisplacement(g), dzOf(z.tail(nz)));
    };
    const Eigen::MatrixXd hs = hessianFD(shared, 3 + nz, step);
    const Eigen::VectorXd gr = gradientFD(shared, 3 + nz, step);
    for (int a = 0; a < 3 + nz; ++a) {
        const int ra = a < 3 ? a : zAt + a - 3;
        o.gradient(ra) = gr(a);
        for (int b = 0; b < 3 + nz; ++b) {
            o.u(ra, b < 3 ? b : zAt + b - 3) = hs(a, b);
        }
    }
    const int m = total - 3;
    const Eigen::MatrixXd bw = o.u.topRightCorner(3, m);
    o.h = o.u.topLeftCorner<3, 3>() - bw * o.u.bottomRightCorner(m, m).ldlt().solve(bw.transpose());
    return o;
}

/// SynGrasp's K = G (Kc^-1 + J Kq^-1 J^T + J S Kz^-1 S^T J^T)^-1 G^T (Malvezzi, Gioioso, Salvietti,
/// Prattichizzo, "SynGrasp", IEEE RAM 2015), for a hand whose contacts all stick. Each contact is
/// a 3-axis spring Kc = S_p between the object and the link in the contact frame Lf; G^T maps the
/// object displacement eps to the contacts' relative displacement, J the joints' motion. Both come
/// from the contacts' first-order twists (mechanics/ContactJacobian.h: the kinematics, nothing of
/// the stiffness solve); Kq = diag(s_a) + the coupling per finger, Kz^-1 = 0 for a rigid synergy.
inline Eigen::Matrix3d synGraspStiffness(const Grasp& g)
{
    const Transform2 objectPose = fromPose(g.objectPose);
    int rows = 0;
    int joints = 0;
    std::vector<FingerJacobians> jac;
    for (const Finger& f : g.fingers) {
        jac.push_back(fingerJacobians(f, objectPose));
        rows += 3 * static_cast<int>(jac.back().contacts.size());
        joints += static_cast<int>(f.joints.size());
    }
    Eigen::MatrixXd gt = Eigen::MatrixXd::Zero(rows, 3);
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows, joints);
    Eigen::MatrixXd kcInverse = Eigen::MatrixXd::Zero(rows, rows);
    Eigen::MatrixXd kqInverse = Eigen::MatrixXd::Zero(joints, joints);
    int row = 0;
    int joint = 0;
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        const int n = static_cast<int>(g.fingers[i].joints.size());
        const int m = alphaCount(g.fingers[i]) + n;
        for (const ContactJacobian& cj : jac[i].contacts) {
            for (int c = 0; c < cj.count; ++c) {
                const int z = cj.index[static_cast<std::size_t>(c)];
                if (z < 3) {
                    gt.block(row, z, 3, 1) = cj.twists.col(c);
                } else if (z >= 3 + m - n) { // a joint: beta_a at 3 + m - n + a
                    j.block(row, joint + z - (3 + m - n), 3, 1) = -cj.twists.col(c);
                }
            }
            kcInverse.block<3, 3>(row, row) = cj.surfaceStiffness.inverse();
            row += 3;
        }
        if (n > 0) {
            kqInverse.block(joint, joint, n, n) = jointStiffnessMatrix(g.fingers[i]).inverse();
        }
        joint += n;
    }
    Eigen::MatrixXd compliance = kcInverse + j * kqInverse * j.transpose();
    if (g.synergies.any()) {
        Eigen::MatrixXd s(joints, static_cast<Eigen::Index>(g.synergies.count()));
        Eigen::MatrixXd kzInverse = Eigen::MatrixXd::Zero(s.cols(), s.cols());
        for (int r = 0; r < joints; ++r) {
            for (Eigen::Index k = 0; k < s.cols(); ++k) {
                s(r, k) = g.synergies.matrix[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
            }
        }
        for (Eigen::Index k = 0; k < s.cols(); ++k) {
            const double kz = g.synergies.stiffness[static_cast<std::size_t>(k)];
            kzInverse(k, k) = isRigidSynergy(kz) ? 0.0 : 1.0 / kz;
        }
        compliance += j * s * kzInverse * s.transpose() * j.transpose();
    }
    return gt.transpose() * compliance.ldlt().solve(gt);
}

} // namespace prehensile::test
