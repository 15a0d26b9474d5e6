// Batch evaluation (design/Evaluate.h): each design equals analyze() of the grasp with its values
// set, on random grasps and for any thread count; bad input is refused naming the row and path.
#include "design/Evaluate.h"
#include "RandomGrasps.h"
#include "mechanics/ParameterPath.h"
#include "model/PaperExample.h"

#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace prehensile;

namespace {

/// Every joint stiffness and contact curvature of the grasp, by path (what a study varies).
std::vector<std::string> studyPaths(const Grasp& g)
{
    std::vector<std::string> out;
    for (const std::string& p : designParameterPaths(g)) {
        if (p.ends_with(".stiffness") || p.ends_with(".kappa_f") || p.ends_with(".normal_force")) {
            out.push_back(p);
        }
    }
    return out;
}

} // namespace

TEST(Evaluate, EveryRowEqualsAnalyzeOfItsDesignOnRandomGrasps)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> factor(0.7, 1.3);
    int compared = 0;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const Grasp grasp = test::randomGrasp(seed);
        const std::vector<std::string> paths = studyPaths(grasp);
        ASSERT_FALSE(paths.empty());
        Grasp probe = grasp;
        const std::size_t rows = 6;
        std::vector<double> values;
        for (std::size_t r = 0; r < rows; ++r) {
            for (const std::string& p : paths) {
                values.push_back(resolveParameter(probe, p).ref.value() * factor(rng));
            }
        }
        EvaluateOptions options;
        options.outputs = {EvaluateOutput::Eigenvalues, EvaluateOutput::Verdict, EvaluateOutput::Stiffness,
                           EvaluateOutput::Wrench};
        options.threads = 2;
        const EvaluateResult result = evaluateDesigns(grasp, paths, values, options);
        ASSERT_TRUE(result.ok) << result.error;
        ASSERT_EQ(result.rows, rows);
        for (std::size_t r = 0; r < rows; ++r) {
            Grasp g = grasp;
            for (std::size_t k = 0; k < paths.size(); ++k) {
                ParameterResolution res = resolveParameter(g, paths[k]);
                res.ref.set(values[r * paths.size() + k]);
                res.ref.stopFollowing();
            }
            AnalysisOptions ao;
            ao.sensitivities = false;
            const Analysis a = analyze(g, ao);
            ASSERT_EQ(result.verdicts[r], static_cast<std::int8_t>(a.verdict)) << seed << " row " << r;
            ASSERT_EQ(result.output(EvaluateOutput::Verdict)(static_cast<Eigen::Index>(r), 0),
                      static_cast<double>(a.verdict));
            if (!a.valid()) {
                continue;
            }
            const auto row = static_cast<Eigen::Index>(r);
            for (int c = 0; c < 3; ++c) {
                // The same code on the same values: equal, not close.
                EXPECT_EQ(result.output(EvaluateOutput::Eigenvalues)(row, c), a.eigenvalues(c));
                EXPECT_EQ(result.output(EvaluateOutput::Wrench)(row, c), a.wrench(c));
                for (int d = 0; d < 3; ++d) {
                    EXPECT_EQ(result.output(EvaluateOutput::Stiffness)(row, 3 * c + d), a.stiffness(c, d));
                }
            }
            ++compared;
        }
    }
    EXPECT_GT(compared, 150);
}

TEST(Evaluate, TheThreadCountChangesNothing)
{
    const Grasp grasp = paperExample();
    const std::vector<std::string> paths{"fingers[0].joints[1].contacts[0].kappa_f", "fingers[1].joints[0].stiffness"};
    std::vector<double> values;
    for (int r = 0; r < 2000; ++r) {
        values.push_back(50.0 + 0.2 * r);
        values.push_back(0.1 + 0.0005 * r);
    }
    EvaluateOptions options;
    options.outputs = {EvaluateOutput::Eigenvalues, EvaluateOutput::Eigenvectors};
    options.threads = 1;
    const EvaluateResult one = evaluateDesigns(grasp, paths, values, options);
    options.threads = 5;
    std::atomic<std::size_t> done{0};
    options.done = &done;
    const EvaluateResult five = evaluateDesigns(grasp, paths, values, options);
    ASSERT_TRUE(one.ok && five.ok);
    EXPECT_EQ(done.load(), 2000u);
    EXPECT_TRUE(one.output(EvaluateOutput::Eigenvalues) == five.output(EvaluateOutput::Eigenvalues));
    EXPECT_TRUE(one.output(EvaluateOutput::Eigenvectors) == five.output(EvaluateOutput::Eigenvectors));
    EXPECT_TRUE(one.verdicts == five.verdicts);
    EXPECT_EQ(one.output(EvaluateOutput::Stiffness).rows(), 0); // not asked for
}

TEST(Evaluate, BadInputIsRefusedNamingTheRowAndThePath)
{
    const Grasp grasp = paperExample();
    const std::vector<std::string> paths{"fingers[0].joints[1].stiffness"};
    std::vector<double> values{0.5, 0.6, -4.0, 0.7};
    EvaluateResult r = evaluateDesigns(grasp, paths, values);
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.error.find("row 2: fingers[0].joints[1].stiffness"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("-4"), std::string::npos) << r.error;
    EvaluateOptions mark;
    mark.refuseInvalidValues = false;
    r = evaluateDesigns(grasp, paths, values, mark);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.rowErrors.size(), 1u);
    EXPECT_EQ(r.rowErrors[0].row, 2u);
    EXPECT_TRUE(std::isnan(r.output(EvaluateOutput::Eigenvalues)(2, 0)));
    EXPECT_EQ(r.verdicts[2], static_cast<std::int8_t>(Verdict::Degenerate));
    values[1] = std::nan("");
    r = evaluateDesigns(grasp, paths, values, mark);
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.error.find("values[1, 0] (fingers[0].joints[1].stiffness): expected a finite number"),
              std::string::npos)
        << r.error;
    r = evaluateDesigns(grasp, {"fingers[4].joints[0].stiffness"}, std::vector<double>{1.0});
    EXPECT_NE(r.error.find("fingers[4]"), std::string::npos) << r.error;
    r = evaluateDesigns(grasp, {"fingers[0].joints[0].stiffness", "object.pose.x"}, std::vector<double>{1.0, 2.0, 3.0});
    EXPECT_NE(r.error.find("not a whole number of rows"), std::string::npos) << r.error;
    // An outline of no size is a refused value too, though no analysis sees it.
    r = evaluateDesigns(grasp, {"object.outline.radius"}, std::vector<double>{0.01, -0.01});
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.error.find("row 1: the object outline is not valid there: object.outline.radius: expected a positive"),
              std::string::npos)
        << r.error;
    EvaluateOptions threads;
    threads.threads = -2;
    r = evaluateDesigns(grasp, paths, std::vector<double>{1.0}, threads);
    EXPECT_NE(r.error.find("threads"), std::string::npos) << r.error;
}

TEST(Evaluate, CancelStopsAndSaysSo)
{
    const Grasp grasp = paperExample();
    std::vector<double> values(100000, 0.5);
    std::atomic<bool> cancel{true};
    EvaluateOptions options;
    options.cancel = &cancel;
    const EvaluateResult r = evaluateDesigns(grasp, {"fingers[0].joints[1].stiffness"}, values, options);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.error, "cancelled");
}

TEST(Evaluate, OutputNamesReadBack)
{
    for (int k = 0; k <= static_cast<int>(EvaluateOutput::Valid); ++k) {
        const auto o = static_cast<EvaluateOutput>(k);
        EXPECT_EQ(evaluateOutputFromName(evaluateOutputName(o)), o);
    }
    EXPECT_FALSE(evaluateOutputFromName("lambda").has_value());
    EXPECT_EQ(evaluateOutputColumns(EvaluateOutput::Stiffness), 9);
}
