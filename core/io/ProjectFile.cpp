// Placeholder until the loader lands; see ProjectFile.h.
#include "io/ProjectFile.h"

namespace prehensile {

LoadResult parseProject(const std::string&)
{
    return {std::nullopt, {"", "project files cannot be read yet"}};
}
LoadResult loadProjectFile(const std::string&)
{
    return {std::nullopt, {"", "project files cannot be read yet"}};
}
std::string serializeProject(const Grasp&)
{
    return "{}\n";
}

} // namespace prehensile
