#pragma once

#include "io/ProjectFile.h"
#include "model/Grasp.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace prehensile::test {

/// Every projects/*.grasp.json, loaded, with its file name; sorted by name.
inline std::vector<std::pair<std::string, Grasp>> exampleGrasps()
{
    std::vector<std::pair<std::string, Grasp>> out;
    const std::filesystem::path dir = std::filesystem::path(PREHENSILE_SOURCE_DIR) / "projects";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.ends_with(".grasp.json")) {
            LoadResult r = loadProjectFile(entry.path().string());
            if (!r.ok()) {
                throw std::runtime_error(name + ": " + r.error.message);
            }
            out.emplace_back(name, std::move(*r.grasp));
        }
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
}

} // namespace prehensile::test
