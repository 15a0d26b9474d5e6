#include "Commands.h"

#include "export/MjcfExport.h"
#include "export/SvgExport.h"
#include "io/SafeWrite.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace prehensile::cli {

void addExportCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string output;
        std::string format;
        bool noLegend = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "export",
        "Export the grasp: as a drawing (svg: as the editor's canvas draws it, to scale in mm, with a "
        "legend of the verdict and eigenvalues) or as a MuJoCo model (mjcf: fingers as spring-loaded joint "
        "chains carrying the analysed pre-torques, the object on a planar joint, one soft contact per "
        "analysed contact; docs/simulation.md)",
        options->file);
    cmd->add_option("--format", options->format, "svg or mjcf")->required()->check(CLI::IsMember({"svg", "mjcf"}));
    cmd->add_flag("--no-legend", options->noLegend, "svg: no legend below the drawing");
    cmd->add_option("-o,--output", options->output, "file to write")->required();
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        std::string text;
        try {
            if (options->format == "svg") {
                SvgOptions so;
                so.legend = !options->noLegend;
                text = exportSvg(*grasp, analyze(*grasp, AnalysisOptions{.sensitivities = false}), so);
            } else {
                const MjcfModel model = exportMjcf(*grasp);
                text = model.xml;
                for (const std::string& note : model.notes) {
                    std::cerr << "prehensile-cli: " << options->file << ": " << note << "\n";
                }
            }
        } catch (const std::exception& e) {
            std::cerr << "prehensile-cli: " << options->file << ": " << e.what() << "; nothing written\n";
            state.exitCode = BadInput;
            return;
        }
        if (const SafeWriteResult written = writeFileSafely(options->output, text); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        std::cout << "wrote " << options->output << "\n";
    });
}

} // namespace prehensile::cli
