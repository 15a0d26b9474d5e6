// Bad input and degenerate grasps give an error naming the field and the value, never numbers.

#include "TestGrasps.h"
#include "mechanics/Analysis.h"
#include "model/Finite.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

using namespace prehensile;

namespace {

Contact& contactOf(Grasp& g, int finger, int joint)
{
    return g.fingers[static_cast<std::size_t>(finger)].joints[static_cast<std::size_t>(joint)].link.contacts[0];
}

void expectProblem(const Grasp& g, Verdict verdict, const std::string& path, const std::string& message)
{
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, verdict);
    EXPECT_FALSE(a.valid());
    ASSERT_FALSE(a.problems.empty());
    EXPECT_EQ(a.problems.front().path, path);
    EXPECT_EQ(a.problems.front().message, message);
    EXPECT_TRUE(a.sensitivities.empty());
}

} // namespace

TEST(Validation, PaperExampleHasNoProblem)
{
    EXPECT_TRUE(validateGrasp(test::paperExample()).empty());
}

TEST(Validation, CurvatureSumMustBePositive)
{
    Grasp g = test::paperExample();
    contactOf(g, 1, 0).kappaFinger = -150.0;
    expectProblem(g, Verdict::Degenerate, "fingers[1].joints[0].contacts[0].kappa_o",
                  "fingers[1].joints[0].contacts[0].kappa_o: kappa_o + kappa_f must be > 0 1/m (the surfaces would "
                  "overlap), got 100 + -150 = -50 1/m");
    EXPECT_EQ(validateGrasp(g).front().kind, ProblemKind::Degenerate);
    contactOf(g, 1, 0).kappaFinger = -100.0; // exactly zero is degenerate too
    EXPECT_EQ(analyze(g).verdict, Verdict::Degenerate);
}

TEST(Validation, SurfaceStiffnessMustBePositiveDefinite)
{
    Grasp g = test::paperExample();
    contactOf(g, 0, 1).surfaceStiffness(0, 1) = 600.0;
    contactOf(g, 0, 1).surfaceStiffness(1, 0) = 600.0;
    const Analysis a = analyze(g);
    ASSERT_FALSE(a.problems.empty());
    EXPECT_EQ(a.problems.front().path, "fingers[0].joints[1].contacts[0].surface_stiffness");
    // The real reason, each number with its unit: the coupling beats the diagonal (600 > 500).
    EXPECT_EQ(a.problems.front().message,
              "fingers[0].joints[1].contacts[0].surface_stiffness: S_p must be positive definite, but its couplings "
              "(xy 600 N/m) are too strong for its diagonal (x 500 N/m, y 500 N/m, zeta 10 Nm/rad): with each axis "
              "scaled by its own stiffness the smallest eigenvalue is -0.2 (needs > 0), and S_p gives way along "
              "(x, y, zeta) = (1 m, -1 m, 0 rad)");
    contactOf(g, 0, 1).surfaceStiffness(1, 0) = 0.0;
    EXPECT_EQ(analyze(g).problems.front().message,
              "fingers[0].joints[1].contacts[0].surface_stiffness: S_p must be symmetric");
}

TEST(Validation, SurfaceStiffnessIsJudgedAxisByAxisInItsOwnUnits)
{
    // diag(1e9 N/m, 1e9 N/m, 1e-4 Nm/rad) is positive definite; it was refused as "its smallest
    // eigenvalue is 0.0001 N/m", N/m and Nm/rad compared as one number.
    Grasp g = test::paperExample();
    contactOf(g, 0, 1).surfaceStiffness = Eigen::Vector3d(1e9, 1e9, 1e-4).asDiagonal();
    EXPECT_TRUE(validateGrasp(g).empty()) << validateGrasp(g).front().message;
    EXPECT_TRUE(analyze(g).valid()) << analyze(g).reason;
    // With a coupling that the scaled matrix still holds (|x_zeta| < sqrt(1e9 * 1e-4) = 316 N/rad).
    contactOf(g, 0, 1).surfaceStiffness(0, 2) = contactOf(g, 0, 1).surfaceStiffness(2, 0) = 300.0;
    EXPECT_TRUE(validateGrasp(g).empty()) << validateGrasp(g).front().message;
    // Past it: refused, naming the coupling and the axes with their units.
    contactOf(g, 0, 1).surfaceStiffness(0, 2) = contactOf(g, 0, 1).surfaceStiffness(2, 0) = 400.0;
    const std::vector<GraspProblem> p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().path, "fingers[0].joints[1].contacts[0].surface_stiffness");
    EXPECT_NE(p.front().message.find("its couplings (x_zeta 400 N/rad) are too strong for its diagonal (x 1e+09 N/m, "
                                     "y 1e+09 N/m, zeta 1e-04 Nm/rad)"),
              std::string::npos)
        << p.front().message;
    // A zero or negative axis: named with its unit.
    contactOf(g, 0, 1).surfaceStiffness = Eigen::Vector3d(500.0, -2.0, 10.0).asDiagonal();
    EXPECT_EQ(validateGrasp(g).front().message,
              "fingers[0].joints[1].contacts[0].surface_stiffness: S_p must be positive definite, but its y stiffness "
              "is -2 N/m: every axis needs a stiffness > 0 (x and y in N/m, zeta in Nm/rad)");
}

TEST(Validation, JointStiffnessMustBePositive)
{
    Grasp g = test::paperExample();
    g.fingers[1].joints[0].stiffness = -3.0;
    expectProblem(g, Verdict::Degenerate, "fingers[1].joints[0].stiffness",
                  "fingers[1].joints[0].stiffness: expected a positive number, got -3");
    g.fingers[1].joints[0].stiffness = 0.0;
    EXPECT_EQ(analyze(g).problems.front().message, "fingers[1].joints[0].stiffness: expected a positive number, got 0");
}

TEST(Validation, NormalForceMustPress)
{
    Grasp g = test::paperExample();
    contactOf(g, 0, 0).normalForce = -2.0;
    expectProblem(g, Verdict::Degenerate, "fingers[0].joints[0].contacts[0].normal_force",
                  "fingers[0].joints[0].contacts[0].normal_force: the normal force must press (> 0 N), got -2 N");
}

TEST(Validation, NonFiniteNumbersAreNamed)
{
    Grasp g = test::paperExample();
    contactOf(g, 1, 1).kappaObject = std::numeric_limits<double>::quiet_NaN();
    expectProblem(g, Verdict::Degenerate, "fingers[1].joints[1].contacts[0].kappa_o",
                  "fingers[1].joints[1].contacts[0].kappa_o: expected a finite number, got NaN");
    g = test::paperExample();
    g.fingers[0].base.x = std::numeric_limits<double>::infinity();
    expectProblem(g, Verdict::Degenerate, "fingers[0].base.x", "fingers[0].base.x: expected a finite number, got inf");
    g = test::paperExample();
    g.fingers[0].joints[1].initialValue = -std::numeric_limits<double>::infinity();
    expectProblem(g, Verdict::Degenerate, "fingers[0].joints[1].q0",
                  "fingers[0].joints[1].q0: expected a finite number, got -inf");
}

TEST(Validation, GraspWithoutContactIsDegenerate)
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts.clear();
        }
    }
    expectProblem(g, Verdict::Degenerate, "fingers", "fingers: no finger touches the object: the grasp has no contact");
}

TEST(Validation, CountLimits)
{
    Grasp g = test::paperExample();
    g.fingers.resize(17, g.fingers[0]);
    EXPECT_EQ(analyze(g).problems.front().message, "fingers: at most 16 fingers, got 17");
}

TEST(Degeneracy, FreeSlidingMotionIsReportedNotShownAsNumbers)
{
    // A palm contact whose sliding block of U_ww is singular: the pre-force term
    // f_x [k_o k_o; k_o -k_f] cancels K^T S_p K for one normal force. Find it by bisection on
    // det(U_alpha alpha) and check that the analysis refuses it.
    Grasp g = test::paperExample();
    Contact palm = contactOf(g, 0, 0);
    palm.position = 0.0;
    palm.surfaceOffset = 0.0;
    Finger f;
    f.name = "palm";
    f.base = {0.0, 0.0, 0.0};
    f.baseContacts.push_back(palm);
    const double sy = 500.0, sz = 10.0, ko = 100.0, kf = 200.0;
    auto det = [&](double force) {
        const double a = sy + sz * ko * ko - force * ko;
        const double b = sy - sz * ko * kf - force * ko;
        const double d = sy + sz * kf * kf + force * kf;
        return a * d - b * b;
    };
    double lo = 1.0, hi = 2000.0;
    ASSERT_LT(det(lo) * det(hi), 0.0);
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (det(lo) * det(mid) <= 0.0 ? hi : lo) = mid;
    }
    f.baseContacts[0].normalForce = 0.5 * (lo + hi);
    g.fingers.push_back(f);
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::Degenerate);
    ASSERT_FALSE(a.problems.empty());
    EXPECT_EQ(a.problems.back().path, "fingers[2]");
    EXPECT_NE(a.problems.back().message.find("fingers[2]: the finger has a free motion (U_ww is singular"),
              std::string::npos)
        << a.problems.back().message;
    // Slightly more force and the contact slides away by itself: unstable, not degenerate.
    g.fingers[2].baseContacts[0].normalForce *= 1.01;
    const Analysis b = analyze(g);
    EXPECT_TRUE(b.valid());
    EXPECT_EQ(b.fingers[2].internalNegativeModes, 1);
}

TEST(Verdict, UnbalancedForcesAreNotInEquilibrium)
{
    Grasp g = test::paperExample();
    contactOf(g, 0, 0).normalForce = 3.0;
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::NotInEquilibrium);
    EXPECT_FALSE(a.stable());
    EXPECT_GT(a.wrench.head<2>().norm(), 0.5);
    EXPECT_NE(a.reason.find("is not zero"), std::string::npos);
}

TEST(Verdict, StrongCurvatureMakesTheGraspUnstable)
{
    // dH/dkappa_o = f_x b b^T < 0 (eq. (34)): a sharper object loses the rotational stiffness.
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts[0].kappaObject = 300.0;
        }
    }
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::Unstable) << a.reason;
    EXPECT_LT(a.eigenvalues(0), 0.0);
}

TEST(Validation, OutlineSizesAreChecked)
{
    Grasp g = test::paperExample();
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.0;
    expectProblem(g, Verdict::Degenerate, "object.outline.radius",
                  "object.outline.radius: expected a positive number, got 0");
    g.objectShape.kind = OutlineKind::RoundedPolygon;
    g.objectShape.vertices = {{0.0, 0.0}, {0.01, 0.0}, {0.02, 0.0}};
    expectProblem(g, Verdict::Degenerate, "object.outline.vertices",
                  "object.outline.vertices: the vertices enclose no area (they lie on one line)");
    g.objectShape.vertices.push_back({0.0, 0.01});
    EXPECT_TRUE(analyze(g).valid());
}

TEST(Validation, TextsAreLimitedAsTheFileLoaderLimitsThem)
{
    Grasp g = test::paperExample();
    g.name = std::string(GraspLimits::maxNameBytes, 'n');
    g.description = std::string(GraspLimits::maxDescriptionBytes, 'd');
    g.fingers[1].name = std::string(GraspLimits::maxNameBytes, 'f');
    EXPECT_TRUE(validateTexts(g).empty());
    g.fingers[1].name += "\xc3\xa9"; // one more character, two more bytes of UTF-8
    g.description += "d";
    const std::vector<GraspProblem> problems = validateTexts(g);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].path, "description");
    EXPECT_EQ(problems[0].message, "description: expected a string of at most 65536 bytes, got one of 65537 bytes");
    EXPECT_EQ(problems[1].path, "fingers[1].name");
    EXPECT_EQ(problems[1].message, "fingers[1].name: expected a string of at most 256 bytes, got one of 258 bytes");
    // The mechanics do not care: the analysis of the same grasp is unchanged.
    EXPECT_TRUE(validateGrasp(g).empty());
}

namespace {

/// Every kind of double at the edges of the format, both signs: zeros, subnormals, the smallest
/// and largest normals, infinities, and NaNs quiet, signalling and with payloads.
std::vector<double> edgeValues()
{
    using L = std::numeric_limits<double>;
    std::vector<double> v = {0.0,
                             L::denorm_min(),
                             L::min() / 2.0,
                             std::nextafter(L::min(), 0.0),
                             L::min(),
                             1.0,
                             std::nextafter(L::max(), 0.0),
                             L::max(),
                             L::infinity(),
                             L::quiet_NaN(),
                             L::signaling_NaN(),
                             std::bit_cast<double>(std::uint64_t{0x7ff0000000000001ULL}),
                             std::bit_cast<double>(std::uint64_t{0x7fffffffffffffffULL}),
                             std::bit_cast<double>(std::uint64_t{0x7feffffffffffffeULL})};
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
        v.push_back(-v[i]);
    }
    return v;
}

} // namespace

TEST(Finite, TheExponentCarryTellsFiniteFromNonFiniteAtEveryEdgeOfTheFormat)
{
    for (const double v : edgeValues()) {
        EXPECT_EQ(noNonFinite(nonFiniteCarry(v)), std::isfinite(v)) << std::bit_cast<std::uint64_t>(v);
        // OR-ed with a finite value's carry, the verdict is the value's own
        EXPECT_EQ(noNonFinite(nonFiniteCarry(v) | nonFiniteCarry(1.0)), std::isfinite(v));
    }
}

TEST(Finite, OneNonFiniteValueIsFoundAtAnyPositionOfAnyLength)
{
    // Lengths around the two-at-a-time loop's pairs and its odd tail; the finite values are the
    // largest and smallest of the format, so that only the exponent's all-ones pattern can fail.
    using L = std::numeric_limits<double>;
    const double bad[] = {L::infinity(), -L::infinity(), L::quiet_NaN(), -L::quiet_NaN()};
    for (std::size_t n = 0; n <= 41; ++n) {
        std::vector<double> values(n);
        for (std::size_t i = 0; i < n; ++i) {
            values[i] = i % 3 == 0 ? L::max() : i % 3 == 1 ? -L::denorm_min() : -L::min();
        }
        EXPECT_TRUE(allFiniteValues(values.data(), static_cast<std::ptrdiff_t>(n))) << n;
        for (std::size_t at = 0; at < n; ++at) {
            for (const double b : bad) {
                std::vector<double> withBad = values;
                withBad[at] = b;
                EXPECT_FALSE(allFiniteValues(withBad.data(), static_cast<std::ptrdiff_t>(n))) << n << " " << at;
            }
        }
    }
    Eigen::MatrixXd m = Eigen::MatrixXd::Constant(3, 7, 2.0);
    EXPECT_TRUE(allFiniteEntries(m));
    m(2, 6) = L::quiet_NaN();
    EXPECT_FALSE(allFiniteEntries(m));
}

TEST(Validation, EveryNumberOfAContactJointAndBaseIsCheckedForFinitenessWhereverItIs)
{
    // The fast check of a valid grasp (no message built) must let no non-finite value through:
    // each field in turn, on a base contact and on a link contact, as NaN and as +-inf.
    Grasp paper = test::paperExample();
    Contact baseContact = paper.fingers[1].joints[0].link.contacts[0];
    paper.fingers[1].baseContacts.push_back(baseContact);
    ASSERT_TRUE(validateGrasp(paper).empty());
    using L = std::numeric_limits<double>;
    const double bad[] = {L::quiet_NaN(), L::infinity(), -L::infinity()};
    const auto expectNamed = [](const Grasp& g, const std::string& path) {
        const std::vector<GraspProblem> problems = validateGrasp(g);
        ASSERT_FALSE(problems.empty()) << path;
        EXPECT_EQ(problems.front().path, path);
    };
    struct ContactField {
        const char* key;
        double Contact::*member;
    };
    const ContactField contactFields[] = {
        {"position", &Contact::position},      {"surface_offset", &Contact::surfaceOffset},
        {"normal_tilt", &Contact::normalTilt}, {"kappa_f", &Contact::kappaFinger},
        {"kappa_o", &Contact::kappaObject},    {"normal_force", &Contact::normalForce},
        {"friction", &Contact::friction},      {"tangential_force", &Contact::tangentialForce}};
    for (const double b : bad) {
        for (const ContactField& field : contactFields) {
            Grasp g = paper;
            g.fingers[1].joints[1].link.contacts[0].*field.member = b;
            expectNamed(g, std::string("fingers[1].joints[1].contacts[0].") + field.key);
            g = paper;
            g.fingers[1].baseContacts[0].*field.member = b;
            expectNamed(g, std::string("fingers[1].contacts[0].") + field.key);
        }
        for (int entry = 0; entry < 9; ++entry) {
            Grasp g = paper;
            g.fingers[0].joints[0].link.contacts[0].surfaceStiffness(entry) = b;
            expectNamed(g, "fingers[0].joints[0].contacts[0].surface_stiffness");
        }
        struct JointField {
            const char* key;
            double* (*member)(Joint&);
        };
        const JointField jointFields[] = {{"offset_angle", [](Joint& j) { return &j.offsetAngle; }},
                                          {"q0", [](Joint& j) { return &j.initialValue; }},
                                          {"stiffness", [](Joint& j) { return &j.stiffness; }},
                                          {"length", [](Joint& j) { return &j.link.length; }},
                                          {"thickness", [](Joint& j) { return &j.link.thickness; }}};
        for (const JointField& field : jointFields) {
            Grasp g = paper;
            *field.member(g.fingers[0].joints[1]) = b;
            expectNamed(g, std::string("fingers[0].joints[1].") + field.key);
        }
        for (const char* key : {"x", "y", "theta"}) {
            Grasp g = paper;
            double& value = key[0] == 'x'   ? g.fingers[1].base.x
                            : key[0] == 'y' ? g.fingers[1].base.y
                                            : g.fingers[1].base.theta;
            value = b;
            expectNamed(g, std::string("fingers[1].base.") + key);
        }
    }
}

TEST(Validation, AnOutlineOfEveryKindIsCheckedFieldByField)
{
    // The outline's fast check (no path strings for a valid one) against the full one: every
    // field of every kind, at good and bad values, gives the problems validateObjectShape gives.
    using L = std::numeric_limits<double>;
    const double values[] = {0.02,     0.0,           -0.02,          L::denorm_min(),
                             L::max(), L::infinity(), -L::infinity(), L::quiet_NaN()};
    struct Kind {
        OutlineKind kind;
        std::vector<double ObjectShape::*> fields;
    };
    const Kind kinds[] = {{OutlineKind::Circle, {&ObjectShape::radius}},
                          {OutlineKind::Ellipse, {&ObjectShape::semiAxisX, &ObjectShape::semiAxisY}},
                          {OutlineKind::Stadium, {&ObjectShape::radius, &ObjectShape::length}}};
    int invalid = 0;
    for (const Kind& kind : kinds) {
        Grasp g = test::paperExample();
        g.objectShape.kind = kind.kind;
        g.objectShape.radius = g.objectShape.semiAxisX = g.objectShape.semiAxisY = g.objectShape.length = 0.03;
        ASSERT_TRUE(validateGrasp(g).empty());
        std::vector<double*> targets;
        for (double ObjectShape::*f : kind.fields) {
            targets.push_back(&(g.objectShape.*f));
        }
        targets.push_back(&g.objectShape.placement.x);
        targets.push_back(&g.objectShape.placement.y);
        targets.push_back(&g.objectShape.placement.theta);
        for (double* target : targets) {
            const double kept = *target;
            for (const double v : values) {
                *target = v;
                const std::vector<GraspProblem> full = validateObjectShape(g.objectShape);
                const std::vector<GraspProblem> all = validateGrasp(g);
                ASSERT_EQ(all.size(), full.size()) << v;
                for (std::size_t i = 0; i < full.size(); ++i) {
                    EXPECT_EQ(all[i].path, full[i].path);
                    EXPECT_EQ(all[i].message, full[i].message);
                }
                invalid += full.empty() ? 0 : 1;
            }
            *target = kept;
        }
    }
    // radii and lengths fail at 0, -0.02, +-inf and NaN; placements at +-inf and NaN
    EXPECT_EQ(invalid, 5 * 5 + 3 * 3 * 3);
}
