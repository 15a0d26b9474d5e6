#pragma once

#include "design/Optimise.h"
#include "design/StabilityMap.h"
#include "script/EditScript.h"

#include <QString>
#include <optional>
#include <ostream>

namespace prehensile::widgets {

class MainWindow;

/// Runs an edit script on a main window, as a user would: drags are mouse events on the
/// canvas, edits are the commands the panels push (undoable), checks and analysis are the live
/// ones. Each step prints one line; an expect that does not hold is reported and the script
/// goes on. At the end the project, the analysis JSON and a PNG of the window are written to
/// the output folder as STEM.grasp.json, STEM.analysis.json and STEM.png.
class ScriptRunner {
public:
    /// Exit statuses of `prehensile --headless --script`.
    enum Status { AllHeld = 0, ExpectationFailed = 1, ScriptError = 2 };

    ScriptRunner(MainWindow* window, const QString& outputDir, std::ostream& out);

    Status run(const EditScript& script, const QString& stem);

    int expectations() const { return expectations_; }
    int failures() const { return failures_; }

private:
    bool step(const ScriptStep& s);
    bool drag(const ScriptStep& s);
    bool set(const ScriptStep& s);
    /// save, screenshot and write_analysis: the file in the output folder (save: or the project's).
    bool write(const ScriptStep& s);
    /// Selects the step's target; false (reported) when it names no part of the grasp.
    bool selectTarget(const ScriptStep& s);
    bool expect(const ScriptStep& s);
    bool map(const ScriptStep& s);
    bool optimise(const ScriptStep& s);
    bool writeOutputs(const QString& stem);
    /// True (with `why`) when `path` is the file of the project being edited.
    bool replacesProject(const QString& path, QString* why) const;
    QString outputPath(const std::string& file) const;
    void settle();
    void say(const ScriptStep& s, const std::string& what);
    bool error(const ScriptStep& s, const std::string& what);

    MainWindow* window_;
    QString outputDir_;
    std::ostream& out_;
    int expectations_ = 0;
    int failures_ = 0;
    std::optional<StabilityMap> map_;         ///< the last map step's, for expect's "map"
    std::optional<OptimiseResult> optimised_; ///< the last optimise step's, for expect's "optimised"
};

} // namespace prehensile::widgets
