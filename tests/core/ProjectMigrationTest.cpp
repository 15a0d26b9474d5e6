// A key newer than a file's format version is refused naming the file's own version and the
// version the key came with, whichever migration finds it.
#include "io/ProjectFile.h"

#include <gtest/gtest.h>

#include <string>

namespace prehensile {
namespace {

/// A small project of format `version` with `joint` and `contact` spliced into its one joint and
/// contact, and `top` into the document.
std::string project(int version, const std::string& joint, const std::string& contact, const std::string& top = "")
{
    return R"({"format": "prehensile-grasp", "version": )" + std::to_string(version) + top + R"(,
  "object": {"pose": {"x": 0, "y": 0.02, "theta": 0})" +
           R"(},
  "fingers": [
    {"base": {"x": 1, "y": 0, "theta": 0},
     "joints": [{"type": "prismatic", "q0": 0, "stiffness": 800, "length": 0)" +
           joint + R"(,
                 "contacts": [{"position": 0, "side": "right", "surface_offset": 0, "kappa_f": 0, "kappa_o": 100,
                               "surface_stiffness": {"x": 500, "y": 500, "zeta": 10}, "normal_force": 2)" +
           contact + R"(}]}]},
    {"base": {"x": -1, "y": 0, "theta": 0}}
  ]
})";
}

struct NewerKey {
    const char* joint;
    const char* contact;
    const char* top;
    int since;
    const char* path;
    const char* words; ///< "has no ..." as the message says it
};

TEST(ProjectMigration, ANewerKeyNamesTheFilesOwnVersion)
{
    const NewerKey keys[] = {
        {R"(, "closing_direction": -1)", "", "", 2, "fingers[0].joints[0].closing_direction",
         "has no closing_direction (it came with version 2)"},
        {"", R"(, "friction": 0.5)", "", 3, "fingers[0].joints[0].contacts[0].friction",
         "has no friction (it came with version 3)"},
        {"", "", R"(, "gravity": {"x": 0, "y": -9.81})", 4, "gravity", "has no gravity (it came with version 4)"},
        {"", R"(, "contact_model": "sliding")", "", 5, "fingers[0].joints[0].contacts[0].contact_model",
         "has no contact_model (it came with version 5)"},
        {"", R"(, "on": "face", "s": 0)", "", 7, "fingers[0].joints[0].contacts[0].on",
         "has no on (it came with version 7)"},
        {R"(, "q_min": -1)", "", "", 7, "fingers[0].joints[0].q_min", "has no q_min (it came with version 7)"},
        {R"(, "q_max": 1)", "", "", 7, "fingers[0].joints[0].q_max", "has no q_max (it came with version 7)"},
    };
    for (const NewerKey& key : keys) {
        for (int version = 1; version < key.since; ++version) {
            SCOPED_TRACE(std::string(key.path) + " in version " + std::to_string(version));
            const LoadResult r = parseProject(project(version, key.joint, key.contact, key.top));
            ASSERT_FALSE(r.ok());
            EXPECT_EQ(r.error.path, key.path);
            EXPECT_EQ(r.error.message,
                      std::string(key.path) + ": format version " + std::to_string(version) + " " + key.words);
        }
        // From the version it came with, the key loads.
        EXPECT_TRUE(parseProject(project(key.since, key.joint, key.contact, key.top)).ok())
            << parseProject(project(key.since, key.joint, key.contact, key.top)).error.message;
    }
}

TEST(ProjectMigration, ARigidSurfaceNamesTheFilesOwnVersion)
{
    std::string text = project(2, "", "");
    const std::string zeta = R"("zeta": 10)";
    text.replace(text.find(zeta), zeta.size(), R"("zeta": "rigid")");
    const LoadResult r = parseProject(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.message, "fingers[0].joints[0].contacts[0].surface_stiffness.zeta: format version 2 has no "
                               "rigid surfaces (they came with version 6)");
}

} // namespace
} // namespace prehensile
