// Rolling and sticking contacts (docs/analysis.md, "Contact models"): the analytic H^fs, Q_i, G^fs,
// joint torques and sensitivities against the explicit energy (eq. (20)) with the constraints
// applied, differentiated by finite differences, on seeded random grasps; the ordering of the three
// models; the slip verdict, validation, the file and the large-motion minimiser.

#include "EnergyOracle.h"
#include "ParameterAccess.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "equilibrium/ForceBalance.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/LoadedEquilibrium.h"
#include "model/Validation.h"
#include "quality/LoadMargin.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

std::vector<Contact*> contactsOf(Finger& f)
{
    std::vector<Contact*> out;
    for (Contact& c : f.baseContacts) {
        out.push_back(&c);
    }
    for (Joint& j : f.joints) {
        for (Contact& c : j.link.contacts) {
            out.push_back(&c);
        }
    }
    return out;
}

std::vector<Contact*> contactsOf(Grasp& g)
{
    std::vector<Contact*> out;
    for (Finger& f : g.fingers) {
        for (Contact* c : contactsOf(f)) {
            out.push_back(c);
        }
    }
    return out;
}

/// A random grasp whose contacts slide, roll or stick at random, with friction and, at rolling and
/// sticking contacts, a tangential force inside the friction cone.
Grasp randomModelGrasp(std::uint32_t seed)
{
    Grasp g = test::randomGrasp(seed);
    std::mt19937 rng(seed * 7919u + 13u);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    for (Contact* c : contactsOf(g)) {
        const int pick = std::uniform_int_distribution<int>(0, 2)(rng);
        c->model = pick == 0 ? ContactModel::Sliding : pick == 1 ? ContactModel::Rolling : ContactModel::Sticking;
        c->friction = uni(0.2, 1.5);
        c->tangentialForce = c->model == ContactModel::Sliding ? 0.0 : uni(-0.9, 0.9) * c->friction * c->normalForce;
    }
    return g;
}

/// w = T w_free, built here from the models without the library's basis: a rolling contact keeps
/// r with (alpha_o, alpha_f) = (-r, r) (equal arc lengths, opposite frame axes), a sticking one none.
Eigen::MatrixXd constraintMap(const Finger& finger)
{
    Finger copy = finger;
    const std::vector<Contact*> contacts = contactsOf(copy);
    const int nc = static_cast<int>(contacts.size());
    const int m = 2 * nc + static_cast<int>(finger.joints.size());
    std::vector<Eigen::VectorXd> columns;
    for (int c = 0; c < nc; ++c) {
        Eigen::VectorXd o = Eigen::VectorXd::Zero(m);
        Eigen::VectorXd f = Eigen::VectorXd::Zero(m);
        o(2 * c) = 1.0;
        f(2 * c + 1) = 1.0;
        switch (contacts[static_cast<std::size_t>(c)]->model) {
        case ContactModel::Sliding:
            columns.push_back(o);
            columns.push_back(f);
            break;
        case ContactModel::Rolling:
            columns.push_back(f - o);
            break;
        case ContactModel::Sticking:
            break;
        }
    }
    for (int k = 2 * nc; k < m; ++k) {
        columns.push_back(Eigen::VectorXd::Unit(m, k));
    }
    Eigen::MatrixXd t(m, static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) {
        t.col(static_cast<Eigen::Index>(k)) = columns[k];
    }
    return t;
}

struct ConstrainedOracle {
    Eigen::Matrix3d h;
    Eigen::MatrixXd q;             ///< 3 x dim w
    Eigen::Vector3d wrench;        ///< dU/deps
    Eigen::VectorXd freeGradient;  ///< T^T dU/dw: zero at the pre-forces and pre-torques
    Eigen::VectorXd jointGradient; ///< dU/dbeta: zero when the joint torques are right
    Eigen::MatrixXd freeInternal;  ///< T^T U_ww T
};

/// The finger's energy by finite differences (full z), then the minimisation over w = T w_free.
ConstrainedOracle constrainedOracle(const Grasp& g, int finger)
{
    const test::OracleFinger o = test::oracleFinger(g, finger);
    const Eigen::MatrixXd t = constraintMap(g.fingers[static_cast<std::size_t>(finger)]);
    const Eigen::Index m = t.rows();
    ConstrainedOracle out;
    out.wrench = o.gradient.head<3>();
    out.freeGradient = t.transpose() * o.gradient.tail(m);
    const Eigen::Index joints = static_cast<Eigen::Index>(g.fingers[static_cast<std::size_t>(finger)].joints.size());
    out.jointGradient = o.gradient.tail(joints);
    out.h = o.uzz.topLeftCorner<3, 3>();
    out.q = Eigen::MatrixXd::Zero(3, m);
    if (t.cols() == 0) {
        out.freeInternal.resize(0, 0);
        return out;
    }
    out.freeInternal = t.transpose() * o.uzz.bottomRightCorner(m, m) * t;
    const Eigen::MatrixXd be = t.transpose() * o.uzz.bottomLeftCorner(m, 3);
    const Eigen::MatrixXd x = out.freeInternal.inverse() * be;
    out.q = -(t * x).transpose();
    out.h -= be.transpose() * x;
    return out;
}

double maxAbs(const Eigen::MatrixXd& m)
{
    return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}

Grasp withEveryContact(Grasp g, ContactModel model)
{
    for (Contact* c : contactsOf(g)) {
        c->model = model;
        c->friction = 0.8;
        c->tangentialForce = 0.0;
    }
    return g;
}

/// Every finger stable by itself in the sliding model: U_ww positive definite (then the constrained
/// minima exist too, over subspaces).
bool fingersStableAlone(const Grasp& g)
{
    const Analysis a = analyze(g);
    if (!a.valid()) {
        return false;
    }
    for (const FingerAnalysis& f : a.fingers) {
        if (f.internalNegativeModes > 0) {
            return false;
        }
    }
    return true;
}

} // namespace

TEST(ContactModels, MatchEnergyOracleOnRandomGrasps)
{
    constexpr int grasps = 120;
    int rolling = 0;
    int sticking = 0;
    int checkedQ = 0;
    double worstH = 0.0;
    double worstQ = 0.0;
    for (int seed = 1; seed <= grasps; ++seed) {
        const Grasp g = randomModelGrasp(static_cast<std::uint32_t>(seed));
        for (const Contact* c : contactsOf(const_cast<Grasp&>(g))) {
            rolling += c->model == ContactModel::Rolling;
            sticking += c->model == ContactModel::Sticking;
        }
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            const ConstrainedOracle o = constrainedOracle(g, static_cast<int>(i));
            const FingerAnalysis& fa = a.fingers[i];
            h += o.h;
            wrench += o.wrench;
            const double forceScale = maxAbs(o.wrench) + 1.0;
            // The pre-forces hold every free alpha (a rolling contact's tangential force too) and
            // the pre-torques every joint: the explicit energy is stationary in w_free.
            EXPECT_LE(maxAbs(o.freeGradient), 1e-7 * forceScale) << "seed " << seed << " finger " << i;
            EXPECT_LE(maxAbs(o.jointGradient), 1e-7 * forceScale) << "seed " << seed << " finger " << i;
            EXPECT_LE(maxAbs(fa.wrench - o.wrench), 1e-8 * forceScale) << "seed " << seed << " finger " << i;
            if (o.freeInternal.size() > 0) {
                // Q_i multiplies by (T^T U_ww T)^-1, which amplifies the oracle's own error (about
                // 1e-9 of U) by its (Jacobi-scaled) condition number: judge it where that stays
                // below 1e4.
                const Eigen::VectorXd d = o.freeInternal.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
                const Eigen::JacobiSVD<Eigen::MatrixXd> svd(d.asDiagonal() * o.freeInternal * d.asDiagonal());
                const double condition =
                    svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
                if (condition < 1e4) {
                    const double eq = maxAbs(fa.q - o.q) / std::max(1.0, maxAbs(o.q));
                    worstQ = std::max(worstQ, eq);
                    EXPECT_LE(eq, 1e-5) << "seed " << seed << " finger " << i;
                    ++checkedQ;
                }
            }
            // The constrained rows of Q_i follow the constraints exactly.
            Finger copy = g.fingers[i];
            const std::vector<Contact*> contacts = contactsOf(copy);
            for (std::size_t c = 0; c < contacts.size(); ++c) {
                const auto k = static_cast<Eigen::Index>(2 * c);
                if (contacts[c]->model == ContactModel::Rolling) {
                    EXPECT_EQ(fa.q.col(k), (-fa.q.col(k + 1)).eval()) << "seed " << seed;
                } else if (contacts[c]->model == ContactModel::Sticking) {
                    EXPECT_TRUE(fa.q.col(k).isZero(0.0) && fa.q.col(k + 1).isZero(0.0)) << "seed " << seed;
                }
            }
        }
        const double scale = maxAbs(a.stiffness);
        const double eh = maxAbs(a.stiffness - h) / scale;
        worstH = std::max(worstH, eh);
        // The oracle's second differences of the energy keep about 1e-7 of |H| (step 3e-5, O(h^4)).
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << h;
        EXPECT_LE(maxAbs(a.wrench - wrench), 1e-8 * (maxAbs(wrench) + 1.0)) << "seed " << seed;
    }
    std::printf("constrained grasps: %d (%d rolling, %d sticking contacts), worst relative error H %.3g, Q %.3g "
                "(%d fingers)\n",
                grasps, rolling, sticking, worstH, worstQ, checkedQ);
    EXPECT_GT(rolling, 60);
    EXPECT_GT(sticking, 60);
    EXPECT_GT(checkedQ, 150);
}

TEST(ContactModels, SensitivitiesMatchFiniteDifferencesOfStiffness)
{
    // dH/dp of every parameter against central differences of the (oracle-checked) analytic H in p,
    // Richardson-extrapolated over a sweep of steps (as in SensitivityTest): the paper's formulas
    // hold in every model (the curvatures of a sticking contact have none: b = 0).
    for (int seed = 1; seed <= 40; ++seed) {
        const Grasp g = randomModelGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        const double hScale = maxAbs(a.stiffness);
        for (const Sensitivity& s : a.sensitivities) {
            Grasp probe = g;
            const double p = test::parameterRef(probe, s);
            const Eigen::Matrix3d an = s.stiffnessDerivative();
            double best = std::numeric_limits<double>::infinity();
            for (double rel : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
                const double step = rel * std::max(std::abs(p), 1.0);
                auto diff = [&](double hh) {
                    Grasp plus = g;
                    Grasp minus = g;
                    test::parameterRef(plus, s) += hh;
                    test::parameterRef(minus, s) -= hh;
                    AnalysisOptions o;
                    o.sensitivities = false;
                    return Eigen::Matrix3d((analyze(plus, o).stiffness - analyze(minus, o).stiffness) / (2.0 * hh));
                };
                const Eigen::Matrix3d fd = (4.0 * diff(step / 2.0) - diff(step)) / 3.0;
                best = std::min(best, maxAbs(fd - an));
            }
            const double scale = std::max(maxAbs(an), 1e-4 * hScale / std::max(std::abs(p), 1.0));
            EXPECT_LE(best, 1e-4 * scale) << "seed " << seed << " " << parameterPath(s) << "\nanalytic\n" << an;
            // d lambda_p / dp = v_p^T dH v_p with the same dH.
            for (int k = 0; k < 3; ++k) {
                const Eigen::Vector3d v = a.eigenvectors.col(k);
                EXPECT_NEAR(s.eigenvalueDerivatives(k), v.dot(an * v), 1e-12 * (maxAbs(an) + 1e-300));
            }
        }
    }
}

TEST(ContactModels, CurvatureCrossTermVanishesByStationarity)
{
    // The general dH/dkappa = f_x b b^T + b u^T + u b^T with u = (J_c [I; Q^T])^T S_p e_zeta - f_n b_f
    // reduces to the paper's rank-one formula because u = 0: at a sliding contact by the
    // stationarity in alpha_f, at a rolling one by the stationarity in its one free coordinate
    // (docs/analysis.md). u from the Jacobians and Q_i on random grasps.
    double worst = 0.0;
    int rolling = 0;
    int sliding = 0;
    for (int seed = 1; seed <= 60; ++seed) {
        const Grasp g = randomModelGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << a.reason;
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            const FingerJacobians jac = fingerJacobians(g.fingers[i], fromPose(g.objectPose));
            const FingerAnalysis& fa = a.fingers[i];
            const int nc = static_cast<int>(jac.contacts.size());
            for (int c = 0; c < nc; ++c) {
                const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
                if (cj.model == ContactModel::Sticking) {
                    EXPECT_TRUE(fa.q.col(2 * c).isZero(0.0) && fa.q.col(2 * c + 1).isZero(0.0));
                    continue;
                }
                const Eigen::Matrix3d jm = contactDeformationJacobian(cj, fa.q, nc);
                const Eigen::Vector3d g3 = (cj.surfaceStiffness.row(2) * jm).transpose();
                const Eigen::Vector3d fb = cj.normalForce * fa.q.col(2 * c + 1);
                const double scale = g3.norm() + fb.norm();
                if (scale == 0.0) {
                    continue;
                }
                worst = std::max(worst, (g3 - fb).norm() / scale);
                (cj.model == ContactModel::Rolling ? rolling : sliding) += 1;
            }
        }
    }
    std::printf("cross term |u| / (|J^T S e_zeta| + |f_n b_f|): at most %.3g (%d sliding, %d rolling)\n", worst,
                sliding, rolling);
    // u is a difference of two terms computed through Q_i, whose rounding grows with the
    // condition of U_ww (up to about 1e4 on these grasps): 1e-9 leaves room for that, and a
    // missing term would be of the order of the terms themselves.
    EXPECT_LE(worst, 1e-9);
    EXPECT_GT(rolling, 50);
    EXPECT_GT(sliding, 50);
}

TEST(ContactModels, ConstrainedMinimumIsNeverLower)
{
    // Rolling restricts sliding's (alpha_o, alpha_f) to a line, sticking to the point 0: each
    // minimum over a subspace is at least the minimum over the larger space, so
    // H_rolling - H_sliding and H_sticking - H_rolling are positive semidefinite.
    int checked = 0;
    double worst = 0.0;
    for (std::uint32_t seed = 1; checked < 100 && seed < 400; ++seed) {
        const Grasp g = test::randomGrasp(seed);
        if (!fingersStableAlone(g)) {
            continue;
        }
        const Eigen::Matrix3d hs = analyze(withEveryContact(g, ContactModel::Sliding)).stiffness;
        const Analysis ar = analyze(withEveryContact(g, ContactModel::Rolling));
        const Analysis ak = analyze(withEveryContact(g, ContactModel::Sticking));
        ASSERT_TRUE(ar.valid() && ak.valid()) << "seed " << seed << ": " << ar.reason << " / " << ak.reason;
        const double scale = std::max({maxAbs(hs), maxAbs(ar.stiffness), maxAbs(ak.stiffness)});
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> d1(ar.stiffness - hs, Eigen::EigenvaluesOnly);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> d2(ak.stiffness - ar.stiffness, Eigen::EigenvaluesOnly);
        const double low = std::min(d1.eigenvalues()(0), d2.eigenvalues()(0)) / scale;
        worst = std::min(worst, low);
        // Round-off of H is about 1e-13 of its size on these grasps (AccuracyTest).
        EXPECT_GE(low, -1e-10) << "seed " << seed;
        ++checked;
    }
    std::printf("ordered grasps: %d, most negative eigenvalue of a difference %.3g of |H|\n", checked, worst);
    EXPECT_EQ(checked, 100);
}

TEST(ContactModels, StickingPalmContactIsTheSpringSeenThroughTheContact)
{
    // A sticking palm contact has no coordinate that follows: H = U_ee = J_eps^T S_p J_eps plus the
    // pre-force term omega_a (f_n v_y,b + f_t v_x,b) over the eps pairs a before b. With the contact
    // frame Lf at the object origin and along the object frame, J_eps = I, and the only column with
    // omega != 0 is eps_zeta, the last eps column, whose v = 0: H = S_p exactly.
    Grasp g;
    g.objectPose = {0.0, 0.0, 0.0};
    Finger f;
    f.base = {0.0, 0.0, -std::numbers::pi / 2.0}; // the left surface's normal then points along +x
    Contact c;
    c.position = 0.0;
    c.side = Side::Left;
    c.surfaceOffset = 0.0;
    c.kappaFinger = 0.0;
    c.kappaObject = 50.0;
    c.surfaceStiffness = Eigen::Vector3d(3000.0, 800.0, 2.0).asDiagonal();
    c.normalForce = 1.5;
    c.model = ContactModel::Sticking;
    c.friction = 0.5;
    f.baseContacts.push_back(c);
    g.fingers.push_back(f);
    const Analysis a = analyze(g);
    ASSERT_EQ(a.fingers.size(), 1u);
    const Eigen::Matrix3d expected = constrainedOracle(g, 0).h;
    EXPECT_LE(maxAbs(a.stiffness - expected), 1e-6 * maxAbs(expected));
    EXPECT_NEAR(a.stiffness(0, 0), 3000.0, 1e-9);
    EXPECT_NEAR(a.stiffness(1, 1), 800.0, 1e-9);
    EXPECT_NEAR(a.stiffness(2, 2), 2.0, 1e-12);
}

TEST(ContactModels, SlipIsNotAnEquilibrium)
{
    // A sticking contact with a tangential force, balanced by the normal forces; then friction
    // just below and exactly at what it needs.
    Grasp g = test::paperExample();
    {
        Contact& c = g.fingers[0].joints[1].link.contacts[0];
        c.model = ContactModel::Sticking;
        c.friction = 1.0;
        c.tangentialForce = 0.7;
    }
    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    g = *b.grasp;
    Contact& c = g.fingers[0].joints[1].link.contacts[0];
    const double need = 0.7 / c.normalForce;
    ASSERT_TRUE(analyze(g).stable()) << analyze(g).reason;
    c.friction = 0.99 * need;
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::NotInEquilibrium);
    EXPECT_NE(a.reason.find("fingers[0].joints[1].contacts[0]"), std::string::npos) << a.reason;
    EXPECT_NE(a.reason.find("needs friction " + formatNumber(need)), std::string::npos) << a.reason;
    EXPECT_NE(a.reason.find("slips"), std::string::npos) << a.reason;
    EXPECT_DOUBLE_EQ(a.fingers[0].frictionNeeded(1), need);
    EXPECT_EQ(a.fingers[0].frictionNeeded(0), 0.0);
    c.friction = need; // at the cone's edge: holds
    EXPECT_TRUE(analyze(g).stable()) << analyze(g).reason;
}

TEST(ContactModels, ValidationNamesTheField)
{
    Grasp g = test::paperExample();
    Contact& c = g.fingers[1].joints[0].link.contacts[0];
    c.model = ContactModel::Rolling;
    c.friction = 0.0;
    std::vector<GraspProblem> p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().path, "fingers[1].joints[0].contacts[0].friction");
    EXPECT_NE(p.front().message.find("a rolling contact holds only by friction"), std::string::npos)
        << p.front().message;
    EXPECT_FALSE(analyze(g).valid());
    c.model = ContactModel::Sliding;
    c.tangentialForce = 0.2;
    p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().path, "fingers[1].joints[0].contacts[0].tangential_force");
    EXPECT_NE(p.front().message.find("a sliding contact is frictionless"), std::string::npos) << p.front().message;
    c.tangentialForce = std::numeric_limits<double>::infinity();
    p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().path, "fingers[1].joints[0].contacts[0].tangential_force");
}

TEST(ContactModels, ProjectFileKeepsModelAndTangentialForce)
{
    Grasp g = test::paperExample();
    Contact& c = g.fingers[0].joints[1].link.contacts[0];
    c.model = ContactModel::Rolling;
    c.friction = 0.6;
    c.tangentialForce = -0.25;
    g.fingers[1].joints[1].link.contacts[0].model = ContactModel::Sticking;
    g.fingers[1].joints[1].link.contacts[0].friction = 1.2;
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"contact_model\": \"rolling\""), std::string::npos);
    EXPECT_NE(text.find("\"contact_model\": \"sticking\""), std::string::npos);
    EXPECT_NE(text.find("\"tangential_force\": -0.25"), std::string::npos);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.grasp.has_value()) << back.error.message;
    EXPECT_EQ(*back.grasp, g);
    // A sliding contact writes neither key: a sliding grasp's file is as before but its version.
    const std::string plain = serializeProject(test::paperExample());
    EXPECT_EQ(plain.find("contact_model"), std::string::npos);
    EXPECT_EQ(plain.find("tangential_force"), std::string::npos);
}

TEST(ContactModels, ProjectFileRefusesWhatItCannotRead)
{
    std::string text = serializeProject(test::paperExample());
    const std::string key = "\"normal_force\": 2.0";
    ASSERT_NE(text.find(key), std::string::npos);
    std::string wrong = text;
    wrong.replace(wrong.find(key), key.size(), key + ", \"contact_model\": \"gliding\"");
    LoadResult p = parseProject(wrong);
    EXPECT_FALSE(p.grasp.has_value());
    EXPECT_NE(p.error.message.find("fingers[0].joints[0].contacts[0].contact_model"), std::string::npos)
        << p.error.message;
    EXPECT_NE(p.error.message.find("\"gliding\""), std::string::npos) << p.error.message;
    // A version 4 file has no contact models.
    std::string old = text;
    old.replace(old.find(key), key.size(), key + ", \"contact_model\": \"rolling\", \"friction\": 0.5");
    const std::string version = "\"version\": " + std::to_string(projectFormatVersion);
    ASSERT_NE(old.find(version), std::string::npos);
    old.replace(old.find(version), version.size(), "\"version\": 4");
    p = parseProject(old);
    EXPECT_FALSE(p.grasp.has_value());
    EXPECT_NE(p.error.message.find("fingers[0].joints[0].contacts[0].contact_model"), std::string::npos)
        << p.error.message;
    EXPECT_NE(p.error.message.find("format version 4 has no contact_model (it came with version 5)"), std::string::npos)
        << p.error.message;
}

TEST(ContactModels, LargeMotionKeepsTheConstraints)
{
    // The minimiser moves only the free coordinates: at every object displacement a rolling
    // contact keeps alpha_o = -alpha_f and a sticking one alpha = 0, and the energy near the
    // drawn configuration is 1/2 eps^T H^fs eps to third order.
    for (int seed = 1; seed <= 20; ++seed) {
        const Grasp g = randomModelGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        if (!a.valid() || a.fingers.empty()) {
            continue;
        }
        bool stableAlone = true;
        for (const FingerAnalysis& f : a.fingers) {
            stableAlone = stableAlone && f.internalNegativeModes == 0;
        }
        if (!stableAlone) {
            continue;
        }
        const LargeMotionSolver solver(g);
        ASSERT_TRUE(solver.problem().empty()) << solver.problem();
        const Eigen::Vector3d eps = 1e-5 * Eigen::Vector3d(1.0, -0.7, 20.0);
        const LargeMotionResult r = solver.solve(eps);
        const LargeMotionResult back = solver.solve(-eps);
        ASSERT_TRUE(r.ok && back.ok) << "seed " << seed << ": " << r.message << back.message;
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            Finger copy = g.fingers[i];
            const std::vector<Contact*> contacts = contactsOf(copy);
            const Eigen::VectorXd& alpha = r.displacement[i].alpha;
            for (std::size_t c = 0; c < contacts.size(); ++c) {
                const auto k = static_cast<Eigen::Index>(2 * c);
                if (contacts[c]->model == ContactModel::Rolling) {
                    EXPECT_EQ(alpha(k), -alpha(k + 1)) << "seed " << seed;
                } else if (contacts[c]->model == ContactModel::Sticking) {
                    EXPECT_EQ(alpha(k), 0.0);
                    EXPECT_EQ(alpha(k + 1), 0.0);
                }
            }
        }
        // E(eps) + E(-eps) = eps^T H^fs eps + O(eps^4): the linear term G^fs . eps (the forces need
        // not balance) and the cubic one cancel.
        const double even = r.energy + back.energy;
        const double scale = eps.cwiseAbs().dot(a.stiffness.cwiseAbs() * eps.cwiseAbs());
        EXPECT_NEAR(even, eps.dot(a.stiffness * eps), 1e-4 * scale) << "seed " << seed;
    }
}

TEST(ContactModels, BalanceKeepsTangentialForces)
{
    // Balance adjusts the normal forces only; the rolling and sticking contacts' tangential forces
    // stay and the normal forces carry what they leave.
    Grasp g = test::paperExample();
    Contact& c = g.fingers[0].joints[1].link.contacts[0];
    c.model = ContactModel::Sticking;
    c.friction = 0.8;
    c.tangentialForce = 0.4;
    ASSERT_EQ(analyze(g).verdict, Verdict::NotInEquilibrium);
    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    ASSERT_TRUE(b.grasp.has_value());
    EXPECT_EQ(b.grasp->fingers[0].joints[1].link.contacts[0].tangentialForce, 0.4);
    const Analysis after = analyze(*b.grasp);
    EXPECT_TRUE(after.inEquilibrium) << after.reason;
    EXPECT_LE(after.wrench.norm(), 1e-9);
}

TEST(ContactModels, LoadMarginStopsWhereAStickingContactSlips)
{
    // Sticking everywhere, generous normal forces and little friction: the margin is set by the
    // friction cone, and the linear prediction agrees with the energy minimum to first order.
    Grasp g = withEveryContact(test::paperExample(), ContactModel::Sticking);
    for (Contact* c : contactsOf(g)) {
        c->friction = 0.05;
    }
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Stable) << a.reason;
    const LoadMargin m = loadMargin(g, a, 72);
    ASSERT_TRUE(m.ok) << m.error;
    int slipping = 0;
    for (const MarginDirection& d : m.forces) {
        slipping += d.slips;
        if (!d.slips || !std::isfinite(d.margin)) {
            continue;
        }
        // At the margin the first contact sits on its cone's edge, every other inside its cone and
        // pressing (linear model).
        const Eigen::VectorXd fn = m.normalForces + d.margin * (m.forceRates * d.wrench);
        const Eigen::VectorXd ft = m.tangentialForces + d.margin * (m.tangentialRates * d.wrench);
        const auto c = static_cast<Eigen::Index>(d.firstContact);
        EXPECT_NEAR(std::abs(ft(c)), m.friction(c) * fn(c), 1e-9 * fn(c));
        for (Eigen::Index k = 0; k < fn.size(); ++k) {
            EXPECT_GE(fn(k), -1e-9);
            EXPECT_LE(std::abs(ft(k)), m.friction(k) * fn(k) + 1e-9);
        }
    }
    EXPECT_GT(slipping, 36);
    const MarginCheck check = checkMargin(g, a, m, m.weakest, {0.001, 0.01});
    ASSERT_EQ(check.points.size(), 2u);
    EXPECT_TRUE(check.points[0].ok) << check.points[0].message;
    EXPECT_GE(check.agreesUpTo, 0.001) << check.note;
}

TEST(ContactModels, StickingPinchHasItsClosedForm)
{
    // Two prismatic jaws (stiffness s) pinch a disc of radius R with sticking pads (S_p = diag(k_n,
    // k_t, k_zeta), normal force f), the object origin at the centre. The disc turned by zeta moves
    // each glued point by R zeta along the pad and inward by R zeta^2 / 2 against f, so
    //   H_xx = 2 s k_n / (s + k_n)   (each jaw in series with its pad),
    //   H_yy = 2 k_t,   H_zeta = 2 k_t R^2 + 2 k_zeta - 2 f R,   off-diagonals 0.
    // The pads' tangential forces carry the weight and leave H unchanged (their lever arm about the
    // centre lies along the normal); the centre of mass is the origin, so the weight adds nothing.
    const LoadResult r =
        loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/sticking-pinch-under-gravity.grasp.json");
    ASSERT_TRUE(r.ok()) << r.error.message;
    const Grasp& g = *r.grasp;
    const Contact& c = g.fingers[0].joints[0].link.contacts[0];
    const double s = g.fingers[0].joints[0].stiffness;
    const double kn = c.surfaceStiffness(0, 0);
    const double kt = c.surfaceStiffness(1, 1);
    const double kz = c.surfaceStiffness(2, 2);
    const double radius = 1.0 / c.kappaObject;
    const double f = c.normalForce;
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Stable) << a.reason;
    // Rounding of H is about 1e-16 of its largest entry (6000 N/m).
    const double tol = 1e-12 * 6000.0;
    EXPECT_NEAR(a.stiffness(0, 0), 2.0 * s * kn / (s + kn), tol);
    EXPECT_NEAR(a.stiffness(1, 1), 2.0 * kt, tol);
    EXPECT_NEAR(a.stiffness(2, 2), 2.0 * kt * radius * radius + 2.0 * kz - 2.0 * f * radius, tol);
    EXPECT_NEAR(a.stiffness(0, 1), 0.0, tol);
    EXPECT_NEAR(a.stiffness(0, 2), 0.0, tol);
    EXPECT_NEAR(a.stiffness(1, 2), 0.0, tol);
    // Each pad needs half the weight over its normal force.
    const double need = 0.5 * g.load.mass * std::abs(g.load.gravity.y()) / f;
    EXPECT_NEAR(a.fingers[0].frictionNeeded(0), need, 1e-15);
    // The sliding model lets the disc out sideways between the convex pads.
    Grasp sliding = withEveryContact(g, ContactModel::Sliding);
    sliding.load = {};
    EXPECT_EQ(analyze(sliding).verdict, Verdict::Unstable);
}
