#include "design/GraspPlanner.h"

#include "../tools/PlannerGridBox.h"
#include "collision/CloseHand.h"
#include "io/ProjectFile.h"

#include <cstdio>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

namespace prehensile {
namespace {

const std::string sourceDir = PREHENSILE_SOURCE_DIR;

Grasp paperExample()
{
    const LoadResult loaded = loadProjectFile(sourceDir + "/projects/paper-example.grasp.json");
    EXPECT_TRUE(loaded.ok()) << loaded.error.message;
    return *loaded.grasp;
}

nlohmann::json gridFile()
{
    std::ifstream in(sourceDir + "/tests/data/planner/paper-example-grid.json");
    EXPECT_TRUE(in.good()) << "tests/data/planner/paper-example-grid.json is missing: run tests/tools/PlannerGrid";
    return nlohmann::json::parse(in);
}

/// The planner's box round a pose that covers the grid's box round the project's pose: the
/// grid's half-widths plus the offset (the planner searches round the pose it is given).
PlanOptions optionsCovering(const Pose2& offset)
{
    const planner_grid::Box grid;
    PlanOptions o;
    o.lowerOffset = {-grid.halfX - offset.x, -grid.halfY - offset.y, -0.5 * std::numbers::pi - offset.theta};
    o.upperOffset = {grid.halfX - offset.x, grid.halfY - offset.y, 0.5 * std::numbers::pi - offset.theta};
    o.squeezeLower = grid.squeeze;
    o.squeezeUpper = grid.squeeze;
    o.threads = 2;
    return o;
}

// The grid file is what the code computes today: a sample of its points (the best among them),
// recomputed, gives the same verdicts and lambda_min. Tolerance 1e-7 relative: closeHand finds each
// touch to 1e-10 rad, which moves lambda_min by ~1e-9 relative, and a build with other rounding
// (another compiler, the sanitizers) may land elsewhere within that.
TEST(GraspPlanner, GridFileMatchesTheCode)
{
    const Grasp g = paperExample();
    const nlohmann::json grid = gridFile();
    const double rho = planCharacteristicLength(g, {});
    EXPECT_NEAR(grid["characteristic_length"].get<double>(), rho, 1e-15);
    const planner_grid::Box box;
    EXPECT_EQ(grid["grid"][0].get<int>(), box.nx);
    EXPECT_EQ(grid["grid"][1].get<int>(), box.ny);
    EXPECT_EQ(grid["grid"][2].get<int>(), box.ntheta);
    EXPECT_EQ(grid["squeeze"].get<double>(), box.squeeze);
    ASSERT_GE(grid["sample"].size(), 100u);
    int stable = 0;
    for (const nlohmann::json& p : grid["sample"]) {
        const Pose2 pose{p["x"].get<double>(), p["y"].get<double>(), p["theta"].get<double>()};
        const PlanCandidate c = evaluatePlanCandidate(g, pose, box.squeeze, DesignObjective::LambdaMin, rho);
        SCOPED_TRACE("pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) + ", " +
                     std::to_string(pose.theta) + ")");
        EXPECT_EQ(c.feasible, p["feasible"].get<bool>()) << c.violation;
        EXPECT_EQ(c.stable, p["stable"].get<bool>());
        if (p["lambda_min"].is_number()) {
            const double expected = p["lambda_min"].get<double>();
            EXPECT_NEAR(c.lambdaMin, expected, 1e-7 * std::max(1.0, std::abs(expected)));
        } else {
            EXPECT_FALSE(std::isfinite(c.lambdaMin));
        }
        stable += c.feasible && c.stable ? 1 : 0;
    }
    EXPECT_GE(stable, 1); // the best, at least
}

// Issue 32's acceptance asks: from 20 random starting offsets of the object (up to 2 mm and
// 20 deg), the planner finds a stable valid grasp whenever the 100 x 100 x 36 grid has one, within
// 1 % of the grid's best unit-free lambda_min (issue 32), in every run. The grid's best (622 N/m)
// lies at the symmetric pose (x 0.05 mm, theta 0) at the edge of a small stable region (y within
// 0.8 mm of 10, theta within 9 deg of 180; above it the grasp is unstable); the planner's second,
// focused sampling of the part of the box that holds the stable samples finds it from every start
// (measured: the worst run 0.9926 of the grid's best; with the whole box sampled only, 10 of 20).
TEST(GraspPlanner, FindsTheGridsBestFromRandomStartingOffsets)
{
    const Grasp g = paperExample();
    const nlohmann::json grid = gridFile();
    const bool gridHasOne = grid["stable_valid"].get<int>() > 0;
    const double gridBest = grid["best"]["lambda_min"].get<double>();
    ASSERT_TRUE(gridHasOne); // the paper's grasp is stable: the grid finds it
    std::mt19937 random(32);
    std::uniform_real_distribution<double> shift(-0.002, 0.002);
    std::uniform_real_distribution<double> turn(-20.0 * std::numbers::pi / 180.0, 20.0 * std::numbers::pi / 180.0);
    int within = 0; // runs within 1 % of the grid's best
    for (int run = 0; run < 20; ++run) {
        const Pose2 offset{shift(random), shift(random), turn(random)};
        Grasp start = g;
        start.objectPose.x += offset.x;
        start.objectPose.y += offset.y;
        start.objectPose.theta += offset.theta;
        PlanOptions o = optionsCovering(offset);
        o.candidates = 1500;
        o.seed = static_cast<std::uint32_t>(run + 1);
        const PlanResult r = planGrasp(start, o);
        SCOPED_TRACE("run " + std::to_string(run) + ": " + r.message);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_TRUE(r.found);
        const PlanCandidate& best = r.candidates[static_cast<std::size_t>(r.ranking.front())];
        EXPECT_TRUE(best.feasible && best.stable);
        EXPECT_GE(best.objective, 0.99 * gridBest);
        within += best.objective >= 0.99 * gridBest ? 1 : 0;
        EXPECT_LE(static_cast<int>(r.candidates.size()), o.candidates);
    }
    std::printf("runs within 1 %% of the grid's best: %d of 20\n", within);
    EXPECT_EQ(within, 20); // issue 32: within 1 % from every start (measured: the worst 0.9926 of the best)
}

// Each candidate is what closing and analysing the grasp at its pose gives, and a kept grasp is
// the closed grasp of its candidate.
TEST(GraspPlanner, CandidatesAreTheClosedGraspsAnalysed)
{
    const Grasp g = paperExample();
    PlanOptions o = optionsCovering({});
    o.candidates = 120;
    o.keep = 3;
    const PlanResult r = planGrasp(g, o);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.found) << r.message;
    ASSERT_EQ(r.grasps.size(), r.kept.size());
    ASSERT_EQ(r.kept.size(), 3u);
    EXPECT_EQ(r.kept.front(), r.ranking.front());
    // Candidate 0 is the grasp's own pose, the paper's stable grasp: lambda_min as analysed.
    const PlanCandidate& own = r.candidates.front();
    EXPECT_EQ(own.pose, g.objectPose);
    CloseHandOptions co;
    co.squeeze = 8.0;
    const CloseHandResult closed = closeHand(g, co);
    ASSERT_TRUE(closed.ok());
    const double lambda = unitFreeLambdaMin(analyze(*closed.grasp), r.characteristicLength);
    EXPECT_EQ(own.lambdaMin, lambda);
    EXPECT_TRUE(own.feasible && own.stable) << own.violation;
    for (std::size_t k = 0; k < r.grasps.size(); ++k) {
        const PlanCandidate& c = r.candidates[static_cast<std::size_t>(r.kept[k])];
        EXPECT_EQ(r.grasps[k].objectPose, c.pose);
        EXPECT_EQ(unitFreeLambdaMin(analyze(r.grasps[k]), r.characteristicLength), c.objective);
        if (k > 0) {
            const PlanCandidate& before = r.candidates[static_cast<std::size_t>(r.kept[k - 1])];
            EXPECT_GE(before.objective, c.objective);
            // Distinct: 1 % of the box (10 mm, 10 mm, 180 deg) apart along some axis.
            const double apart =
                std::max({std::abs(c.pose.x - before.pose.x) / 0.01, std::abs(c.pose.y - before.pose.y) / 0.01,
                          std::abs(c.pose.theta - before.pose.theta) / std::numbers::pi});
            EXPECT_GE(apart, 0.01 * (1.0 - 1e-9));
        }
    }
}

TEST(GraspPlanner, ThePlanDoesNotDependOnTheThreadCount)
{
    const Grasp g = paperExample();
    PlanOptions o = optionsCovering({0.001, -0.001, 0.1});
    o.candidates = 200;
    o.threads = 1;
    const PlanResult one = planGrasp(g, o);
    o.threads = 3;
    const PlanResult three = planGrasp(g, o);
    ASSERT_EQ(one.candidates.size(), three.candidates.size());
    for (std::size_t i = 0; i < one.candidates.size(); ++i) {
        EXPECT_EQ(one.candidates[i].pose, three.candidates[i].pose);
        EXPECT_EQ(std::isnan(one.candidates[i].objective), std::isnan(three.candidates[i].objective));
        if (!std::isnan(one.candidates[i].objective)) {
            EXPECT_EQ(one.candidates[i].objective, three.candidates[i].objective);
        }
    }
    EXPECT_EQ(one.ranking, three.ranking);
}

TEST(GraspPlanner, SearchesTheSqueezeWithinItsBounds)
{
    const Grasp g = paperExample();
    PlanOptions o = optionsCovering({});
    o.squeezeLower = 4.0;
    o.squeezeUpper = 12.0;
    o.candidates = 150;
    const PlanResult r = planGrasp(g, o);
    ASSERT_TRUE(r.ok) << r.error;
    double lowest = 1e9;
    double highest = 0.0;
    for (const PlanCandidate& c : r.candidates) {
        EXPECT_GE(c.squeeze, 4.0);
        EXPECT_LE(c.squeeze, 12.0);
        lowest = std::min(lowest, c.squeeze);
        highest = std::max(highest, c.squeeze);
    }
    EXPECT_LT(lowest, 6.0);
    EXPECT_GT(highest, 10.0);
}

TEST(GraspPlanner, NoneFoundSaysWhy)
{
    Grasp g = paperExample();
    // The object 60 mm above the fingers' reach (links of 2 x 30 mm from the palm).
    g.objectPose.y += 0.1;
    PlanOptions o;
    o.candidates = 40;
    o.threads = 2;
    const PlanResult r = planGrasp(g, o);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.found);
    EXPECT_TRUE(r.ranking.empty());
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_NE(r.message.find("no stable valid grasp in 40 candidates"), std::string::npos) << r.message;
    // Every candidate was a sample of the box (nothing feasible to search from), and the message
    // names the best one's fault.
    EXPECT_EQ(r.candidates.size(), 40u);
    EXPECT_NE(r.message.find("the best candidate: closing: fingers["), std::string::npos) << r.message;
}

TEST(GraspPlanner, RefusesBadOptionsNamingThem)
{
    const Grasp g = paperExample();
    PlanOptions o;
    o.candidates = 0;
    EXPECT_EQ(planInputError(g, o), "candidates: expected 1 to 100000, got 0");
    o = {};
    o.lowerOffset.x = 0.01;
    EXPECT_NE(
        planInputError(g, o).find("bounds of x: expected finite offsets, the lower not above the upper, got 0.01"),
        std::string::npos)
        << planInputError(g, o);
    o = {};
    o.upperOffset.theta = std::nan("");
    EXPECT_NE(planInputError(g, o).find("bounds of theta"), std::string::npos);
    o = {};
    o.squeezeLower = -1.0;
    o.squeezeUpper = 2.0;
    EXPECT_NE(planInputError(g, o).find("squeeze: expected bounds > 0 N"), std::string::npos);
    o = {};
    o.squeezeLower = 1.0;
    EXPECT_EQ(planInputError(g, o), "squeeze: give both bounds or neither");
    Grasp none = g;
    none.objectShape = {};
    EXPECT_EQ(planInputError(none, {}), "object: it has no outline to place and close the hand onto");
    const PlanResult r = planGrasp(none, {});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "object: it has no outline to place and close the hand onto");
}

} // namespace
} // namespace prehensile
