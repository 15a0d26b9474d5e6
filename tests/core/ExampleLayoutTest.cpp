#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "io/ProjectFile.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace prehensile;

namespace {

std::vector<std::filesystem::path> exampleProjects()
{
    std::vector<std::filesystem::path> out;
    const std::filesystem::path dir = std::filesystem::path(PREHENSILE_SOURCE_DIR) / "projects";
    if (!std::filesystem::is_directory(dir)) {
        return out;
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 11 && name.ends_with(".grasp.json")) {
            out.push_back(entry.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

// Every example in projects/ must come out of the layout checks without an error (what
// `prehensile-cli check` exits 1 on).
TEST(ExampleLayouts, EveryExampleProjectPassesTheLayoutChecks)
{
    const std::vector<std::filesystem::path> files = exampleProjects();
    ASSERT_GE(files.size(), 8u) << "the shipped examples are missing: nothing would be checked";
    for (const std::filesystem::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const LoadResult loaded = loadProjectFile(file.string());
        ASSERT_TRUE(loaded.ok()) << loaded.error.message;
        const std::vector<LayoutFinding> findings = checkLayout(*loaded.grasp);
        EXPECT_FALSE(hasErrors(findings)) << layoutFindingsToText(findings);
    }
}
