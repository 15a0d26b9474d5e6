// The fuzzer's seeds and every input it found a fault with, through the same pipeline as the
// fuzzer (LoadPipeline.h), so the test command checks them without libFuzzer.
#include "LoadPipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace prehensile {
namespace {

namespace fs = std::filesystem;

std::string sourcePath(const std::string& relative)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + relative;
}

std::string readFile(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The files of a folder whose names end in `suffix`, sorted.
std::vector<fs::path> filesIn(const std::string& folder, const std::string& suffix)
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(sourcePath(folder))) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name.size() >= suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string joined(const std::vector<std::string>& lines)
{
    std::string all;
    for (const std::string& line : lines) {
        all += "\n  " + line;
    }
    return all;
}

TEST(FuzzCorpus, EveryExampleProjectLoadsAnalysesAndSavesBack)
{
    const std::vector<fs::path> files = filesIn("projects", ".grasp.json");
    ASSERT_GE(files.size(), 8u);
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const PipelineOutcome outcome = runLoadPipeline(readFile(file));
        EXPECT_TRUE(outcome.broken.empty()) << joined(outcome.broken);
        ASSERT_TRUE(outcome.load.ok()) << outcome.load.error.message;
        ASSERT_TRUE(outcome.verdict.has_value());
        EXPECT_NE(*outcome.verdict, Verdict::Degenerate);
    }
}

TEST(FuzzCorpus, EveryBadFileIsRefusedWithAMessage)
{
    const std::vector<fs::path> files = filesIn("tests/data/bad", ".json");
    ASSERT_GE(files.size(), 40u);
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const PipelineOutcome outcome = runLoadPipeline(readFile(file));
        EXPECT_TRUE(outcome.broken.empty()) << joined(outcome.broken);
        EXPECT_FALSE(outcome.load.ok());
        EXPECT_FALSE(outcome.load.error.message.empty());
    }
}

/// What each input in tests/data/fuzz-regressions/ must now give: the start of the loader's
/// message for a refused file, or of "loads: <verdict>: <reason>" for one that loads.
const std::map<std::string, std::string>& regressionOutcomes()
{
    static const std::map<std::string, std::string> outcomes = {
        // Layout checks on a huge outline: the chord count of an arc overflowed an int (UB).
        {"outline-radius-1e308-chord-count-overflow.json", "loads: stable"},
        // Layout checks on links beyond single precision: infinite overlap depths in the findings.
        // Now a single "checks skipped" finding.
        {"link-thickness-1e308-infinite-overlap.json", "loads: stable"},
        {"link-thickness-1e200-beyond-float-range.json", "loads: stable"},
        // kappa and S_p of 1e-300 against joint stiffnesses of 1e300: H^fs finite, a sensitivity
        // infinite. Now a degenerate analysis that says so.
        // Found by the fuzzer (a timeout): a rounded polygon whose large fillets tessellate finely,
        // ear clipping being quadratic; and a star of 256 filleted corners, some 10^5 points. The
        // collision polygon now has at most 512 vertices.
        {"rounded-polygon-large-fillet-slow-ear-clipping.json", "loads: not in equilibrium"},
        {"star-polygon-256-fillets-huge-outline.json", "loads: stable"},
        {"sensitivity-overflow-with-finite-stiffness.json",
         "loads: degenerate: fingers[0].joints[0].contacts[0].kappa_o: the sensitivity of H^fs to it is not finite"},
    };
    return outcomes;
}

std::string describeOutcome(const PipelineOutcome& outcome)
{
    if (outcome.load.ok()) {
        return std::string("loads: ") + (outcome.verdict ? verdictName(*outcome.verdict) : "?") + ": " + outcome.reason;
    }
    return outcome.load.error.message;
}

TEST(FuzzCorpus, EveryFuzzRegressionHasItsCleanOutcome)
{
    const std::vector<fs::path> files = filesIn("tests/data/fuzz-regressions", ".json");
    EXPECT_EQ(files.size(), regressionOutcomes().size()) << "each regression file needs its expected outcome here";
    for (const fs::path& file : files) {
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        const PipelineOutcome outcome = runLoadPipeline(readFile(file));
        EXPECT_TRUE(outcome.broken.empty()) << joined(outcome.broken);
        const auto expected = regressionOutcomes().find(name);
        ASSERT_NE(expected, regressionOutcomes().end()) << "no expected outcome for " << name;
        EXPECT_EQ(describeOutcome(outcome).substr(0, expected->second.size()), expected->second);
    }
}

} // namespace
} // namespace prehensile
