#include "Commands.h"

#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

namespace prehensile::cli {

void addCheckCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string format = "text";
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(app, "check",
                                      "Layout checks of a grasp project: link-object penetration, "
                                      "link-link overlap, contact gap, normal mismatch, curvatures. "
                                      "Exits 1 when any finding is an error or the checks could not run",
                                      options->file);
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"text", "json"}));
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        const std::vector<LayoutFinding> findings = checkLayout(*grasp);
        std::cout << (options->format == "json" ? layoutFindingsToJson(findings) : layoutFindingsToText(findings));
        if (hasErrors(findings) || checksIncomplete(findings)) {
            state.exitCode = Degenerate;
        }
    });
}

} // namespace prehensile::cli
