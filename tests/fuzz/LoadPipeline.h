#pragma once

#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// What became of one input sent through the whole loading pipeline.
struct PipelineOutcome {
    LoadResult load;                 ///< parseProject(text)
    std::optional<Verdict> verdict;  ///< analyze() of the grasp, when it loaded
    std::string reason;              ///< why the verdict is what it is
    int layoutFindings = 0;          ///< checkLayout() of the grasp, when it loaded
    std::vector<std::string> broken; ///< every rule the pipeline broke; empty when all is well
};

/// Sends a file's text the way the editor and the CLI do: parseProject; then, for a grasp that
/// loads, analyze(), checkLayout(), and serializeProject() read back by parseProject(). Records
/// (never throws) every rule that must hold and did not:
/// - nothing throws; a refused file has a message that starts with its field's path;
/// - a degenerate analysis says why; any other has only finite numbers, eigenvalues ascending;
/// - layout findings hold finite numbers and a message;
/// - the saved text loads back to an equal grasp and saves again to the same text.
PipelineOutcome runLoadPipeline(const std::string& text);

} // namespace prehensile
