#include "Commands.h"

#include "equilibrium/ForceBalance.h"
#include "io/ProjectFile.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

namespace prehensile::cli {

void addBalanceCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string output;
        double minimumForce = BalanceOptions{}.minimumForce;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(app, "balance",
                                      "Balance the contact forces: the normal forces closest to the "
                                      "project's (relative least squares) with G^fs = 0 and every "
                                      "force >= the minimum; writes the balanced project",
                                      options->file);
    cmd->add_option("-o,--output", options->output, "balanced project file to write")->required();
    cmd->add_option("--min-force", options->minimumForce, "smallest normal force, N (> 0)");
    cmd->callback([options, &state]() {
        if (!requirePositiveForce("--min-force", options->minimumForce, state)) {
            return;
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        BalanceOptions bo;
        bo.minimumForce = options->minimumForce;
        const ForceBalance b = balanceForces(*grasp, bo);
        if (!b.balanced) {
            std::cerr << "prehensile-cli: " << options->file << ": " << b.error << "\n";
            state.exitCode = Degenerate;
            return;
        }
        // Written safely: on a full disk or a read-only folder the file named by -o, which may be
        // the input itself, keeps its bytes and the message says why.
        if (const SafeWriteResult written = saveProjectFile(options->output, *b.grasp); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        for (std::size_t c = 0; c < b.contacts.size(); ++c) {
            const ContactRef& r = b.contacts[c];
            std::cout << formatted("%s.normal_force = %.9g N\n", contactPath(r.finger, r.joint, r.contact).c_str(),
                                   b.forces(static_cast<Eigen::Index>(c)));
        }
        std::cout << formatted("residual G^fs = (%.3g N, %.3g N, %.3g Nm)\n", b.residual.x(), b.residual.y(),
                               b.residual.z());
    });
}

} // namespace prehensile::cli
