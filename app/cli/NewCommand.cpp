#include "Commands.h"

#include "design/HandTemplate.h"
#include "io/ProjectFile.h"
#include "io/ProjectVocabulary.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>

namespace prehensile::cli {

void addNewCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string hand = "fingers";
        int fingers = 3;
        int phalanges = 3;
        std::string linkLengths;
        double thickness = HandTemplateSpec{}.linkThickness;
        double palmWidth = 0.0;
        std::string object;
        std::string contactModel = "sliding";
        double friction = 0.0;
        double squeeze = HandTemplateSpec{}.squeeze;
        std::optional<double> padBulge;
        std::string output;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "new", "Build a hand from a template round an object, close it onto the object, balance and analyse it; "
               "writes a stable, layout-valid grasp, or exits 1 saying why none was found and what to change");
    cmd->add_option("--template", options->hand, "fingers (the default) or parallel-gripper")
        ->check(CLI::IsMember({"fingers", "parallel-gripper"}));
    cmd->add_option("--fingers", options->fingers, "fingers, spaced evenly round the object (2 to 8)");
    cmd->add_option("--phalanges", options->phalanges, "links per finger (1 to 10)");
    cmd->add_option("--link-lengths", options->linkLengths,
                    "link lengths base to tip, m, comma-separated (the last repeats; default 0.8 times the "
                    "object's radius, shorter to the tip)");
    cmd->add_option("--thickness", options->thickness, "link thickness, m");
    cmd->add_option("--palm-width", options->palmWidth, "inner width of the palm frame, m (default: searched)");
    cmd->add_option("--object", options->object, "disc:R | ellipse:A,B | stadium:R,L | rounded-square:S,R (m)")
        ->required();
    cmd->add_option("--contact-model", options->contactModel, "sliding, rolling or sticking")
        ->check(CLI::IsMember({"sliding", "rolling", "sticking"}));
    cmd->add_option("--friction", options->friction, "friction coefficient mu of every contact (>= 0)");
    cmd->add_option("--squeeze", options->squeeze, "total of the normal forces, N (> 0)");
    cmd->add_option("--pad-bulge", options->padBulge,
                    "how far each phalanx's rounded pad stands out of its face, m (0: flat phalanges; default "
                    "0.0015 round a stadium or a rounded square, flat round a disc or an ellipse)");
    cmd->add_option("-o,--output", options->output, "project file to write")->required();
    cmd->callback([options, &state]() {
        HandTemplateSpec spec;
        spec.hand = *handTemplateFromName(options->hand);
        spec.fingers = options->fingers;
        spec.phalanges = options->phalanges;
        spec.linkThickness = options->thickness;
        spec.palmWidth = options->palmWidth;
        spec.friction = options->friction;
        spec.squeeze = options->squeeze;
        spec.padBulge = options->padBulge;
        for (const EnumName<ContactModel>& m : contactModelNames) {
            if (m.name == options->contactModel) {
                spec.contactModel = m.value;
            }
        }
        std::string error;
        const std::optional<TemplateObject> object = parseTemplateObject(options->object, error);
        if (!object) {
            std::cerr << "prehensile-cli: --object: " << error << "\n";
            state.exitCode = BadInput;
            return;
        }
        spec.object = *object;
        if (!options->linkLengths.empty()) {
            const std::optional<std::vector<double>> lengths = parseNumberList(options->linkLengths);
            if (!lengths) {
                std::cerr << "prehensile-cli: --link-lengths: expected numbers in m, comma-separated, got \""
                          << options->linkLengths << "\"\n";
                state.exitCode = BadInput;
                return;
            }
            spec.linkLengths = *lengths;
        }
        if (const std::vector<std::string> problems = validateHandTemplate(spec); !problems.empty()) {
            for (const std::string& p : problems) {
                std::cerr << "prehensile-cli: " << p << "\n";
            }
            state.exitCode = BadInput;
            return;
        }
        const HandTemplateResult r = buildHandFromTemplate(spec);
        if (!r.ok()) {
            std::cerr << "prehensile-cli: no stable, layout-valid grasp: " << r.error << "\n";
            std::cerr << "prehensile-cli: nothing written\n";
            state.exitCode = Degenerate;
            return;
        }
        if (const SafeWriteResult written = saveProjectFile(options->output, *r.grasp); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        std::cout << formatted("%s: %s, layout valid (placement %d of those tried)\n", options->output.c_str(),
                               verdictName(r.verdict), r.tried);
    });
}

} // namespace prehensile::cli
