#include "Commands.h"

#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "geometry/ContactGeometry.h"
#include "import/OutlineImport.h"
#include "io/ProjectFile.h"
#include "model/PartPath.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

namespace prehensile::cli {

void addImportOutlineCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string shape;
        std::string into;
        std::string element;
        double scale = 1.0;
        std::string output;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("import-outline", "Make a drawing's closed shape the object's outline: keeps "
                                                         "the fingers, re-derives kappa_o of the contacts that follow "
                                                         "the outline, reports the layout; writes the project");
    cmd->add_option("SHAPE", options->shape, "drawing (.svg or .dxf; by its start otherwise)")->required();
    cmd->add_option("--into", options->into, "project file (.grasp.json) whose outline it replaces")->required();
    cmd->add_option("--element", options->element,
                    "which closed shape, by index (or an SVG element's id), when the drawing has several");
    cmd->add_option("--scale", options->scale, "multiplies the drawing's lengths (after its units), > 0");
    cmd->add_option("-o,--output", options->output, "project file to write")->required();
    cmd->callback([options, &state]() {
        std::optional<Grasp> grasp = loadForCommand(options->into, state);
        if (!grasp) {
            return;
        }
        OutlineImportOptions io;
        io.element = options->element;
        io.scale = options->scale;
        const OutlineImport imported = importOutline(options->shape, io);
        if (!imported.shape) {
            std::cerr << "prehensile-cli: " << options->shape << ": " << imported.error << "\n";
            state.exitCode = BadInput;
            return;
        }
        grasp->objectShape = *imported.shape;
        // The one derivation of kappa_o from the outline, for the contacts that follow it.
        std::vector<DerivedChange> changes;
        deriveContactGeometry(*grasp, &changes);
        if (const std::vector<GraspProblem> problems = validateGrasp(*grasp); !problems.empty()) {
            std::cerr << "prehensile-cli: " << options->shape << ": with this outline, " << problems.front().message
                      << "\n";
            state.exitCode = BadInput;
            return;
        }
        if (const SafeWriteResult written = saveProjectFile(options->output, *grasp); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        for (const DerivedChange& c : changes) {
            std::cout << formatted("%s.%s = %.6g (was %.6g)\n",
                                   contactPath(c.ref.finger, c.ref.joint, c.ref.contact).c_str(), c.field.c_str(),
                                   c.after, c.before);
        }
        std::cout << layoutFindingsToText(checkLayout(*grasp));
    });
}

} // namespace prehensile::cli
