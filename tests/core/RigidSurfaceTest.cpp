// Rigid surfaces (docs/analysis.md, "Rigid surfaces"): a rigid axis of S_p is the constraint
// q_r = 0, solved exactly in the compliance form with C = 0 there; where the rigid constraints
// outnumber what a finger can follow, the object is immobilised at first order and H^fs on the
// rest decides at second order (Rimon and Burdick).

#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "io/AnalysisJson.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/ModeEnergyCurve.h"
#include "mechanics/ParameterPath.h"
#include "quality/LoadMargin.h"

#include "geometry/ContactGeometry.h"
#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace prehensile;

namespace {

Grasp frictionalPinch()
{
    const LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/frictional-pinch.grasp.json");
    EXPECT_TRUE(r.ok()) << r.error.message;
    return *r.grasp;
}

using test::forEachContact;

/// Makes the marked axes rigid: no stiffness, no coupling.
void makeRigid(Contact& c, const std::array<bool, 3>& axes)
{
    for (int a = 0; a < 3; ++a) {
        if (axes[static_cast<std::size_t>(a)]) {
            c.rigid[static_cast<std::size_t>(a)] = true;
            c.surfaceStiffness.row(a).setZero();
            c.surfaceStiffness.col(a).setZero();
        }
    }
}

/// The same grasp with every rigid axis a spring of k times the contact's largest deforming
/// stiffness (N/m on x and y; times (1 cm)^2 in Nm/rad on zeta).
Grasp springsFor(const Grasp& rigid, double k)
{
    Grasp g = rigid;
    forEachContact(g, [&](Contact& c) {
        double big = 0.0;
        for (int a = 0; a < 2; ++a) {
            if (!c.rigid[static_cast<std::size_t>(a)]) {
                big = std::max(big, c.surfaceStiffness(a, a));
            }
        }
        if (!c.rigid[2]) {
            big = std::max(big, 1e4 * c.surfaceStiffness(2, 2));
        }
        big = big > 0.0 ? big : 1000.0;
        for (int a = 0; a < 3; ++a) {
            if (c.rigid[static_cast<std::size_t>(a)]) {
                c.rigid[static_cast<std::size_t>(a)] = false;
                c.surfaceStiffness(a, a) = k * big * (a == 2 ? 1e-4 : 1.0);
            }
        }
    });
    return g;
}

double relativeDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

} // namespace

TEST(RigidSurfaces, PinchOnADiscEqualsItsClosedForm)
{
    // Two prismatic jaws (stiffness s) pinch a disc of radius R between rigid convex pads of
    // radius rho with normal force f, frictionless: a sideways shift y pushes each jaw out by
    // y^2 / (2 (R + rho)) against f, the spin moves nothing (StiffSurfaces derives it):
    //   H_rigid = diag(2 s, -2 f / (R + rho), 0),
    // here unstable sideways. Exact at C = 0: 1e-12 of |H| is rounding.
    Grasp g = frictionalPinch();
    forEachContact(g, [](Contact& c) {
        c.friction = 0.0;
        makeRigid(c, {true, true, true});
    });
    const Contact& pad = g.fingers[0].joints[0].link.contacts[0];
    const double s = g.fingers[0].joints[0].stiffness;
    const double f = pad.normalForce;
    const double radius = 1.0 / pad.kappaObject;
    const double rho = 1.0 / pad.kappaFinger;
    const Eigen::Matrix3d closed = Eigen::Vector3d(2.0 * s, -2.0 * f / (radius + rho), 0.0).asDiagonal();
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_LE(relativeDistance(a.stiffness, closed), 1e-12);
    EXPECT_EQ(a.immobilised, 0);
    EXPECT_TRUE(a.fingers[0].complianceForm);
    EXPECT_EQ(a.verdict, Verdict::Unstable) << a.reason;
    // No sensitivity to a stiffness the rigid axes do not have.
    for (const Sensitivity& sens : a.sensitivities) {
        EXPECT_TRUE(sens.kind != ParameterKind::SurfaceStiffnessX && sens.kind != ParameterKind::SurfaceStiffnessY &&
                    sens.kind != ParameterKind::SurfaceStiffnessZeta)
            << parameterPath(sens);
    }
    // Rigid along the normal only, springs across: the sliding alphas nearly unload the shear and
    // turn springs, but the pre-force terms they trade against make H a little softer than the
    // fully rigid one (a constrained minimum is never lower), and it reaches it as the springs
    // stiffen: within 1e-6 of |H| at 1e6 times, 1e-9 at 1e9 times.
    for (const double factor : {1.0, 1e6, 1e9}) {
        Grasp normalOnly = frictionalPinch();
        forEachContact(normalOnly, [&](Contact& c) {
            c.friction = 0.0;
            makeRigid(c, {true, false, false});
            c.surfaceStiffness(1, 1) *= factor;
            c.surfaceStiffness(2, 2) *= factor;
        });
        const Analysis b = analyze(normalOnly);
        ASSERT_TRUE(b.valid()) << b.reason;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> difference(a.stiffness - b.stiffness);
        EXPECT_GE(difference.eigenvalues()(0), -1e-12 * closed.cwiseAbs().maxCoeff()) << "factor " << factor;
        EXPECT_LE(relativeDistance(b.stiffness, closed), factor == 1.0 ? 1e-2 : 1.0 / factor) << "factor " << factor;
    }
}

TEST(RigidSurfaces, PinchOnAnEllipseEqualsItsClosedForm)
{
    // The pads touch an ellipse at the ends of its semi-axis a (along the jaws), the other
    // semi-axis b: the curvature radius there is R = b^2 / a. The shift y is as on a disc of
    // radius R. A turn theta about the centre moves the pad centre, constrained to the jaw axis,
    // along the pads' parallel curve (radius R + rho at its vertex, a + rho from the centre): to
    // second order the jaw goes out by (a + rho) theta^2 (R - a) / (2 (R + rho)) against f on
    // each side, so H_zeta = 2 f (a + rho) (R - a) / (R + rho); the mirror symmetries leave no
    // coupling. Contacts on the long ends (b < a) spin out; on the short ends (b > a) they hold.
    for (const double ratio : {0.7, 1.3}) {
        Grasp g = frictionalPinch();
        double a = 0.0;
        a = 1.0 / g.fingers[0].joints[0].link.contacts[0].kappaObject; // the contacts' distance from the centre
        const double b = ratio * a;
        const double radius = b * b / a;
        forEachContact(g, [&](Contact& c) {
            c.friction = 0.0;
            c.kappaObjectFromOutline = false;
            c.kappaObject = 1.0 / radius;
            makeRigid(c, {true, true, true});
        });
        const Contact& pad = g.fingers[0].joints[0].link.contacts[0];
        const double s = g.fingers[0].joints[0].stiffness;
        const double f = pad.normalForce;
        const double rho = 1.0 / pad.kappaFinger;
        const Eigen::Matrix3d closed =
            Eigen::Vector3d(2.0 * s, -2.0 * f / (radius + rho), 2.0 * f * (a + rho) * (radius - a) / (radius + rho))
                .asDiagonal();
        const Analysis an = analyze(g);
        ASSERT_TRUE(an.valid()) << an.reason;
        EXPECT_LE(relativeDistance(an.stiffness, closed), 1e-12) << "b / a = " << ratio << "\n" << an.stiffness;
        EXPECT_EQ(an.immobilised, 0);
    }
}

TEST(RigidSurfaces, SpringsApproachTheRigidResultAtOneOverS)
{
    // Every S_p axis from 1e2 to 1e16 N/m (and (1 cm)^2 of it in Nm/rad) on the pinch, on a disc
    // and on the ellipse: the distance to the rigid result falls monotonically, at O(1/S) (the
    // coefficient of S = 1e3..1e4 bounds every stiffer S), to within 1e-9 of |H|.
    for (const double kappaScale : {1.0, 1.0 / 1.69}) {
        Grasp rigid = frictionalPinch();
        forEachContact(rigid, [&](Contact& c) {
            c.friction = 0.0;
            c.kappaObjectFromOutline = false;
            c.kappaObject *= kappaScale;
            makeRigid(c, {true, true, true});
        });
        const Analysis r = analyze(rigid);
        ASSERT_TRUE(r.valid()) << r.reason;
        const double scale = r.stiffness.cwiseAbs().maxCoeff();
        std::vector<double> ks;
        std::vector<double> distance;
        for (int e = 2; e <= 16; ++e) {
            const double k = std::pow(10.0, e);
            Grasp g = rigid;
            forEachContact(g, [&](Contact& c) {
                c.rigid = {false, false, false};
                c.surfaceStiffness = Eigen::Vector3d(k, k, 1e-4 * k).asDiagonal();
            });
            const Analysis a = analyze(g);
            ASSERT_TRUE(a.valid()) << a.reason;
            ks.push_back(k);
            distance.push_back((a.stiffness - r.stiffness).cwiseAbs().maxCoeff());
        }
        const double coefficient = 2.0 * std::max(distance[1] * ks[1], distance[2] * ks[2]);
        for (std::size_t i = 0; i < ks.size(); ++i) {
            EXPECT_LE(distance[i], coefficient / ks[i] + 1e-9 * scale) << "k = " << ks[i];
            if (i > 0) {
                EXPECT_LE(distance[i], distance[i - 1] + 1e-9 * scale) << "not monotone at k = " << ks[i];
            }
        }
        EXPECT_GT(distance[0], 1e3 * 1e-9 * scale); // the O(1/S) term is there
        EXPECT_LT(distance.back(), 1e-9 * scale);
    }
}

TEST(RigidSurfaces, StickingPadsImmobiliseAtFirstOrderAndHoldAtSecond)
{
    // Sticking rigid pads on one-joint jaws: each finger has one coordinate (its jaw) for three
    // rigid rows, so it forbids two directions; together the sideways shift and the spin are
    // immobilised at first order and the jaws' springs hold the squeeze direction: lambda = 2 s.
    Grasp g = frictionalPinch();
    forEachContact(g, [](Contact& c) {
        c.model = ContactModel::Sticking;
        makeRigid(c, {true, true, true});
    });
    const double s = g.fingers[0].joints[0].stiffness;
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_EQ(a.immobilised, 2);
    EXPECT_EQ(a.fingers[0].immobilised.cols(), 2);
    EXPECT_EQ(a.verdict, Verdict::Stable) << a.reason;
    EXPECT_NE(a.reason.find("immobilised at second order"), std::string::npos) << a.reason;
    EXPECT_NEAR(a.eigenvalues(0), 2.0 * s, 1e-12 * s);
    EXPECT_NEAR(std::abs(a.eigenvectors(0, 0)), 1.0, 1e-12); // the squeeze is along the jaws, x
    EXPECT_TRUE(std::isinf(a.eigenvalues(1)) && std::isinf(a.eigenvalues(2)));
    const Immobility im = immobility(a, g);
    ASSERT_TRUE(im.rigid);
    EXPECT_EQ(im.summary, "immobilised at second order");
    ASSERT_EQ(im.firstOrder.size(), 2u);
    ASSERT_EQ(im.secondOrder.size(), 1u);
    EXPECT_EQ(im.secondOrder[0].words, "sliding along (1, 0)");
    // The immobilised directions are where the springs' eigenvalues grow without bound, and the
    // allowed one is their limit.
    const Analysis soft = analyze(springsFor(g, 1e6));
    const Analysis stiff = analyze(springsFor(g, 1e9));
    ASSERT_TRUE(soft.valid() && stiff.valid());
    EXPECT_EQ(soft.immobilised, 0);
    for (const ImmobilityMotion& m : im.firstOrder) {
        const double h6 = m.direction.dot(soft.stiffness * m.direction);
        const double h9 = m.direction.dot(stiff.stiffness * m.direction);
        EXPECT_GT(h6, 100.0 * 2.0 * s);
        EXPECT_NEAR(h9 / h6, 1000.0, 10.0); // linear in the springs
    }
    // O(1/S): 1000 times the springs, a thousandth of the gap (the spin spring is the softest,
    // 1e5 Nm/rad at 1e6).
    EXPECT_NEAR(soft.eigenvalues(0), 2.0 * s, 2.0 * s * 1e-5);
    EXPECT_LE(std::abs(stiff.eigenvalues(0) - 2.0 * s),
              2e-3 * std::abs(soft.eigenvalues(0) - 2.0 * s) + 1e-10 * 2.0 * s);
    // The JSON keeps only finite numbers: the allowed eigenvalue, and the immobilised directions
    // under "immobility".
    const nlohmann::json j = nlohmann::json::parse(analysisToJson(a, g));
    ASSERT_EQ(j["eigenvalues"].size(), 1u);
    EXPECT_NEAR(j["eigenvalues"][0].get<double>(), 2.0 * s, 1e-9 * s);
    EXPECT_EQ(j["immobility"]["summary"], "immobilised at second order");
    EXPECT_EQ(j["immobility"]["first_order"].size(), 2u);
    EXPECT_NE(analysisToText(a, g).find("immobilised at first order: "), std::string::npos);
    // What needs the contact forces' response to a load cannot have it: they are statically
    // indeterminate along the immobilised directions.
    EXPECT_FALSE(loadMargin(g, a).ok);
    EXPECT_NE(loadMargin(g, a).error.find("statically indeterminate"), std::string::npos);
}

TEST(RigidSurfaces, APalmPadImmobilisesEverything)
{
    // A rigid sticking pad on the palm has nothing to follow the object: all three directions are
    // immobilised at first order, and the grasp is stable whatever the jaws do.
    Grasp g = frictionalPinch();
    // The right jaw's pad moved onto its base, where it is (the base frame is the jaw's at q = 0),
    // with the same force: the jaw's own link touches nothing.
    Contact palm = g.fingers[0].joints[0].link.contacts[0];
    setByHand(palm, ContactValue::Geometry); // off its link's profile: typed by hand
    palm.model = ContactModel::Sticking;
    makeRigid(palm, {true, true, true});
    palm.position = g.fingers[0].joints[0].initialValue + g.fingers[0].joints[0].link.contacts[0].position;
    g.fingers[0].joints[0].link.contacts.clear();
    g.fingers[0].baseContacts.push_back(palm);
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_EQ(a.immobilised, 3);
    EXPECT_EQ(a.verdict, Verdict::Stable) << a.reason;
    EXPECT_TRUE(std::isinf(a.eigenvalues(0)));
    EXPECT_EQ(immobility(a, g).summary, "immobilised at first order");
    const nlohmann::json j = nlohmann::json::parse(analysisToJson(a, g));
    EXPECT_EQ(j["eigenvalues"].size(), 0u);
    EXPECT_EQ(j["immobility"]["first_order"].size(), 3u);
}

namespace {

/// A random grasp with random rigid axes (about half of them) and contact models.
Grasp randomRigidGrasp(std::uint32_t seed)
{
    Grasp g = test::randomGrasp(seed);
    std::mt19937 rng(seed * 7919u + 1u);
    std::uniform_int_distribution<int> coin(0, 1);
    std::uniform_int_distribution<int> model(0, 2);
    forEachContact(g, [&](Contact& c) {
        makeRigid(c, {coin(rng) == 1, coin(rng) == 1, coin(rng) == 1});
        c.model = static_cast<ContactModel>(model(rng));
        c.friction = c.model == ContactModel::Sliding ? 0.0 : 1.0;
        c.tangentialForce = 0.0;
    });
    return g;
}

} // namespace

/// The softest spring springsFor(g, k) puts on a rigid axis, in N/m (a zeta axis's Nm/rad times
/// 1e4 / m^2, as springsFor scales them).
double softestAddedSpring(const Grasp& g, double k)
{
    double softest = std::numeric_limits<double>::infinity();
    const Grasp springs = springsFor(g, k);
    for (std::size_t f = 0; f < g.fingers.size(); ++f) {
        const auto visit = [&](const Contact& rigid, const Contact& spring) {
            for (int a = 0; a < 3; ++a) {
                if (rigid.rigid[static_cast<std::size_t>(a)]) {
                    softest = std::min(softest, spring.surfaceStiffness(a, a) * (a == 2 ? 1e4 : 1.0));
                }
            }
        };
        for (std::size_t c = 0; c < g.fingers[f].baseContacts.size(); ++c) {
            visit(g.fingers[f].baseContacts[c], springs.fingers[f].baseContacts[c]);
        }
        for (std::size_t j = 0; j < g.fingers[f].joints.size(); ++j) {
            for (std::size_t c = 0; c < g.fingers[f].joints[j].link.contacts.size(); ++c) {
                visit(g.fingers[f].joints[j].link.contacts[c], springs.fingers[f].joints[j].link.contacts[c]);
            }
        }
    }
    return softest;
}

TEST(RigidSurfaces, RandomGraspsAreTheLimitOfStiffSprings)
{
    // On random grasps with random rigid axes and contact models: H^fs on the allowed
    // displacements is the limit of the springs' at O(1/S), and the springs' stiffness grows like
    // S along every immobilised direction. Judged where the springs are in that regime: S = 1e5
    // and 1e7 times the contact's own stiffness, the softer at least 1e3 times every entry of the
    // rigid H^fs (near-immobilised directions of some grasps reach 1e8 N/m); then 100 times the
    // springs leave at most 1/20 of the gap, and 30 times the stiffness along an immobilised
    // direction. (S_p may span at most 1e12: the validation's margin against round-off.)
    int checked = 0;
    int immobilisedGrasps = 0;
    for (int seed = 1; seed <= 200; ++seed) {
        const Grasp g = randomRigidGrasp(static_cast<std::uint32_t>(seed));
        const Analysis r = analyze(g);
        if (!r.valid() || softestAddedSpring(g, 1e5) < 1e3 * r.stiffness.cwiseAbs().maxCoeff()) {
            continue; // a free motion in the rigid limit, or springs not yet in the O(1/S) regime
        }
        const Analysis soft = analyze(springsFor(g, 1e5));
        const Analysis stiff = analyze(springsFor(g, 1e7));
        ASSERT_TRUE(soft.valid() && stiff.valid()) << "seed " << seed << ": " << soft.reason << " / " << stiff.reason;
        const int d = 3 - r.immobilised;
        const double rounding = 1e-9 * std::max(r.stiffness.cwiseAbs().maxCoeff(), 1e-300) +
                                100.0 * (r.accuracy.stiffnessError + stiff.accuracy.stiffnessError);
        if (d > 0) {
            const Eigen::MatrixXd b = r.eigenvectors.leftCols(d);
            const Eigen::MatrixXd hr = b.transpose() * r.stiffness * b;
            const double gapSoft = (b.transpose() * soft.stiffness * b - hr).cwiseAbs().maxCoeff();
            const double gapStiff = (b.transpose() * stiff.stiffness * b - hr).cwiseAbs().maxCoeff();
            EXPECT_LE(gapStiff, 0.05 * gapSoft + rounding) << "seed " << seed << ": rigid\n"
                                                           << hr << "\nsprings\n"
                                                           << b.transpose() * stiff.stiffness * b;
        }
        for (int p = d; p < 3; ++p) {
            const Eigen::Vector3d v = r.eigenvectors.col(p);
            EXPECT_GT(v.dot(stiff.stiffness * v), 30.0 * v.dot(soft.stiffness * v))
                << "seed " << seed << ": immobilised direction " << v.transpose();
        }
        immobilisedGrasps += r.immobilised > 0 ? 1 : 0;
        ++checked;
    }
    std::printf("rigid random grasps: %d, of which %d immobilised at first order somewhere\n", checked,
                immobilisedGrasps);
    EXPECT_GE(checked, 100);
    EXPECT_GE(immobilisedGrasps, 20);
}

TEST(RigidSurfaces, SensitivitiesMatchCentralDifferences)
{
    // Every sensitivity of a rigid grasp against central differences of analyze() itself: dH/dp
    // for curvatures, joint and the deforming axes' stiffness (the same rank-one form, the rigid
    // rows' multipliers in place of S_p q), and d lambda_1 / dp where the object is immobilised
    // in some directions (the allowed displacements move with p; the derivative of their lowest
    // eigenvalue is still v^T dH v, the limit of the springs').
    int checked = 0;
    for (int seed = 1; seed <= 60; ++seed) {
        Grasp g = randomRigidGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        if (!a.valid() || a.immobilised == 3) {
            continue;
        }
        for (const Sensitivity& s : a.sensitivities) {
            ParameterResolution res = resolveParameter(g, parameterPath(s));
            ASSERT_TRUE(res.ok()) << parameterPath(s) << ": " << res.error;
            const double p0 = res.ref.value();
            const double h = 1e-6 * std::max(std::abs(p0), 1.0);
            res.ref.set(p0 + h);
            const Analysis up = analyze(g);
            res.ref.set(p0 - h);
            const Analysis down = analyze(g);
            res.ref.set(p0);
            ASSERT_TRUE(up.valid() && down.valid());
            if (up.immobilised != a.immobilised || down.immobilised != a.immobilised) {
                continue;
            }
            // Truncation O(h^2) of the difference, plus each side's rounding bound (its accuracy
            // estimate) over 2 h, times 10.
            const double noise = 10.0 * (up.accuracy.stiffnessError + down.accuracy.stiffnessError) / (2.0 * h);
            if (a.immobilised == 0) {
                const Eigen::Matrix3d fd = (up.stiffness - down.stiffness) / (2.0 * h);
                const Eigen::Matrix3d an = s.stiffnessDerivative();
                EXPECT_LE((fd - an).cwiseAbs().maxCoeff(), 1e-5 * an.cwiseAbs().maxCoeff() + noise)
                    << "seed " << seed << " " << parameterPath(s) << "\nfd\n"
                    << fd << "\nanalytic\n"
                    << an;
            } else {
                const double fd = (up.eigenvalues(0) - down.eigenvalues(0)) / (2.0 * h);
                const double an = s.eigenvalueDerivatives(0);
                EXPECT_LE(std::abs(fd - an), 1e-5 * std::abs(an) + noise)
                    << "seed " << seed << " " << parameterPath(s) << " fd " << fd << " analytic " << an;
            }
            ++checked;
        }
    }
    std::printf("sensitivities checked: %d\n", checked);
    EXPECT_GE(checked, 300);
}

TEST(RigidSurfaces, FileRoundTripValidationAndRefusals)
{
    Grasp g = frictionalPinch();
    forEachContact(g, [](Contact& c) {
        setByHand(c, ContactValue::Material); // a material set by hand pins the contact
        makeRigid(c, {true, false, false});
    });
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"x\": \"rigid\""), std::string::npos);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_EQ(*back.grasp, g);
    EXPECT_EQ(serializeProject(*back.grasp), text);

    // A word other than "rigid", and a version 5 file with it, are refused at the field.
    std::string soft = text;
    soft.replace(soft.find("\"rigid\""), 7, "\"soft\"");
    const LoadResult bad = parseProject(soft);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error.path, "fingers[0].joints[0].contacts[0].surface_stiffness.x");
    EXPECT_NE(bad.error.message.find("expected a number (N/m, Nm/rad) or \"rigid\", got \"soft\""), std::string::npos)
        << bad.error.message;
    std::string old = text;
    const std::string current = "\"version\": " + std::to_string(projectFormatVersion);
    old.replace(old.find(current), current.size(), "\"version\": 5");
    const LoadResult v5 = parseProject(old);
    ASSERT_FALSE(v5.ok());
    EXPECT_NE(v5.error.message.find("format version 5 has no rigid surfaces (they came with version 6)"),
              std::string::npos)
        << v5.error.message;

    // A coupling with a rigid axis is an error naming the coupling.
    Grasp coupled = g;
    Contact& c = coupled.fingers[0].joints[0].link.contacts[0];
    c.surfaceStiffness(0, 1) = c.surfaceStiffness(1, 0) = 10.0;
    const Analysis a = analyze(coupled);
    ASSERT_FALSE(a.valid());
    EXPECT_EQ(a.problems.front().path, "fingers[0].joints[0].contacts[0].surface_stiffness.xy");
    EXPECT_NE(a.reason.find("couples the rigid axis x"), std::string::npos) << a.reason;

    // The deforming axes must still be positive definite.
    Grasp negative = g;
    negative.fingers[0].joints[0].link.contacts[0].surfaceStiffness(1, 1) = -1.0;
    EXPECT_FALSE(analyze(negative).valid());

    // Every axis rigid is valid (the classic rigid contact), whatever the numbers stored for them.
    Grasp allRigid = g;
    forEachContact(allRigid, [](Contact& k) { makeRigid(k, {true, true, true}); });
    EXPECT_TRUE(analyze(allRigid).valid());

    // A rigid axis is no parameter to sweep; the large-motion tools say why they cannot follow.
    const ParameterResolution res = resolveParameter(g, "fingers[0].joints[0].contacts[0].surface_stiffness.x");
    EXPECT_FALSE(res.ok());
    EXPECT_NE(res.error.find("rigid along x"), std::string::npos) << res.error;
    EXPECT_TRUE(resolveParameter(g, "fingers[0].joints[0].contacts[0].surface_stiffness.y").ok());
    const LargeMotionSolver solver(g);
    EXPECT_NE(solver.problem().find("surface_stiffness.x is rigid"), std::string::npos) << solver.problem();
    const ModeEnergyCurve curve = modeEnergyCurve(g, analyze(g), 0, 1e-3, 5);
    EXPECT_FALSE(curve.ok);
    EXPECT_NE(curve.message.find("is rigid"), std::string::npos) << curve.message;
}
