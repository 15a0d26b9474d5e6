// The top-level `synergies` key (version 9): read, written, optional, refused in words (shape,
// non-finite, k_z, rank), refused in documents older than 9, and the analysis it changes.

#include "TestGrasps.h"
#include "io/ProjectFile.h"
#include "io/ProjectMigration.h"
#include "mechanics/Analysis.h"
#include "mechanics/ParameterPath.h"
#include "model/Synergies.h"
#include "model/Validation.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace prehensile;

namespace {

/// The paper example (two fingers of two joints) with two synergies: the fingers closing together,
/// and the distal joints against the proximal ones.
Grasp paperWithSynergies()
{
    Grasp g = test::paperExample();
    g.synergies.matrix = {{1.0, 0.5}, {0.8, -1.0}, {1.0, 0.5}, {0.8, -1.0}};
    g.synergies.stiffness = {0.4, rigidSynergy};
    return g;
}

std::string firstProblem(const Grasp& g)
{
    const std::vector<GraspProblem> p = validateGrasp(g);
    return p.empty() ? std::string() : p.front().message;
}

} // namespace

TEST(SynergyFile, RoundTripsWithRigidAndIsOptional)
{
    const Grasp g = paperWithSynergies();
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"version\": 9"), std::string::npos);
    EXPECT_NE(text.find("\"synergies\""), std::string::npos);
    EXPECT_NE(text.find("\"rigid\""), std::string::npos);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.grasp) << back.error.message;
    EXPECT_EQ(*back.grasp, g);
    EXPECT_EQ(serializeProject(*back.grasp), text);
    // Without synergies nothing is written, and the analysis is that of the hand as before.
    EXPECT_EQ(serializeProject(test::paperExample()).find("synergies"), std::string::npos);
}

TEST(SynergyFile, RefusedInVersionsBeforeNine)
{
    std::string text = serializeProject(paperWithSynergies());
    text.replace(text.find("\"version\": 9"), 12, "\"version\": 8");
    const LoadResult r = parseProject(text);
    EXPECT_FALSE(r.grasp);
    EXPECT_EQ(r.error.path, "synergies");
    EXPECT_EQ(r.error.message, "synergies: format version 8 has no synergies (they came with version 9)");
    // A version 8 file without the key reads as before: the step only stamps the version.
    std::string plain = serializeProject(test::paperExample());
    plain.replace(plain.find("\"version\": 9"), 12, "\"version\": 8");
    const LoadResult old = parseProject(plain);
    ASSERT_TRUE(old.grasp) << old.error.message;
    EXPECT_EQ(*old.grasp, test::paperExample());
}

TEST(SynergyFile, BadValuesAreRefusedInWords)
{
    Grasp g = paperWithSynergies();
    g.synergies.matrix.pop_back();
    EXPECT_EQ(firstProblem(g),
              "synergies.matrix: expected 4 rows (one per joint of the hand, finger by finger), got 3");
    g = paperWithSynergies();
    g.synergies.matrix[2] = {1.0};
    EXPECT_EQ(firstProblem(g), "synergies.matrix[2]: expected 2 numbers (one per synergy, as in row 0), got 1");
    g = paperWithSynergies();
    g.synergies.matrix[1][0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(firstProblem(g), "synergies.matrix[1][0]: expected a finite number, got NaN");
    g = paperWithSynergies();
    g.synergies.stiffness = {0.4};
    EXPECT_EQ(firstProblem(g),
              "synergies.stiffness: expected 2 stiffnesses (one per column of synergies.matrix), got 1");
    g.synergies.stiffness = {-3.0, 1.0};
    EXPECT_EQ(firstProblem(g), "synergies.stiffness[0]: expected a number > 0 Nm/rad or \"rigid\", got -3");
    g.synergies.stiffness = {1.0, 0.0};
    EXPECT_EQ(firstProblem(g), "synergies.stiffness[1]: expected a number > 0 Nm/rad or \"rigid\", got 0");
    g = paperWithSynergies();
    for (auto& row : g.synergies.matrix) {
        row[1] = -2.0 * row[0]; // the second synergy repeats the first
    }
    EXPECT_EQ(firstProblem(g), "synergies.matrix: the synergies must be independent (S of full column rank): 2 "
                               "columns but rank 1 (4 joints)");
    // In a file: a string other than "rigid" at its field, and the model's rules at theirs.
    std::string text = serializeProject(paperWithSynergies());
    std::string soft = text;
    soft.replace(soft.find("\"rigid\""), 7, "\"soft\"");
    const LoadResult r = parseProject(soft);
    EXPECT_FALSE(r.grasp);
    EXPECT_EQ(r.error.message,
              "synergies.stiffness[1]: expected a number > 0 Nm/rad or \"rigid\", got string \"soft\"");
    std::string negative = text;
    negative.replace(negative.find("0.4"), 3, "-0.4");
    const LoadResult n = parseProject(negative);
    EXPECT_FALSE(n.grasp);
    EXPECT_EQ(n.error.path, "synergies.stiffness[0]") << n.error.message;
}

// A flexible synergy couples the fingers: H^fs drops below the sum of the fingers' H_i by a
// positive semidefinite term of rank at most the synergies' count (one here), and a stiffer k_z
// brings it back towards the sum.
TEST(SynergyFile, AFlexibleSynergySoftensTheHandByARankOneTerm)
{
    const Grasp plain = test::paperExample();
    const Analysis a0 = analyze(plain);
    Grasp g = paperWithSynergies();
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const FingerAnalysis& f : a.fingers) {
        sum += f.stiffness;
    }
    EXPECT_LE((sum - a0.stiffness).cwiseAbs().maxCoeff(), 1e-12 * a0.stiffness.cwiseAbs().maxCoeff());
    const Eigen::Matrix3d drop = sum - a.stiffness;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(drop);
    const double largest = eig.eigenvalues()(2);
    EXPECT_GT(largest, 1e-6 * a0.stiffness.norm());
    EXPECT_LE(std::abs(eig.eigenvalues()(0)), 1e-10 * largest);
    EXPECT_LE(std::abs(eig.eigenvalues()(1)), 1e-10 * largest);
    g.synergies.stiffness[0] = 4e3;
    const double stiffer = (sum - analyze(g).stiffness).norm();
    EXPECT_LT(stiffer, 1e-2 * drop.norm());
}

// synergies.stiffness[k] is a parameter path for every tool that takes one (batch, map, optimise,
// the Python module resolve paths here); an index past the synergies is named.
TEST(SynergyFile, StiffnessIsAParameterPath)
{
    Grasp g = paperWithSynergies();
    const ParameterResolution r = resolveParameter(g, "synergies.stiffness[0]");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.unit, "Nm/rad");
    EXPECT_EQ(r.ref.value(), 0.4);
    const Eigen::Matrix3d before = analyze(g).stiffness;
    r.ref.set(4.0);
    EXPECT_EQ(g.synergies.stiffness[0], 4.0);
    EXPECT_NE(analyze(g).stiffness, before);
    EXPECT_EQ(resolveParameter(g, "synergies.stiffness[2]").error,
              "synergies.stiffness[2]: there are 2 synergies (synergies.stiffness[0] to synergies.stiffness[1])");
    EXPECT_EQ(resolveParameter(g, "synergies.matrix").error,
              "synergies.matrix: unknown parameter (allowed: \"stiffness\")");
}
