#include "script/ScriptRunner.h"

#include "script/ScriptExpectations.h"

#include "canvas/GraspCanvas.h"
#include "commands/BalanceForcesCommand.h"
#include "commands/CloseHandCommand.h"
#include "commands/ReplaceGraspCommand.h"
#include "commands/ScaleInternalForceCommand.h"
#include "commands/SnapContactCommand.h"
#include "commands/ValueCommands.h"
#include "document/AutosaveController.h"
#include "document/GraspDocument.h"
#include "document/GraspRefPath.h"
#include "document/LayoutChecker.h"
#include "document/SafeSave.h"
#include "geometry/OutlineHandles.h"
#include "io/AnalysisJson.h"
#include "io/DesignJson.h"
#include "io/ProjectFile.h"
#include "io/ProjectVocabulary.h"
#include "mechanics/ParameterPath.h"
#include "model/Validation.h"
#include "panels/optimise/OptimisePanel.h"
#include "panels/optimise/OptimiseRunner.h"
#include "window/AnalysisViews.h"
#include "window/EditController.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMouseEvent>
#include <QUndoStack>
#include <cmath>
#include <sstream>

namespace prehensile::widgets {

namespace {

std::string num(double v)
{
    return formatScriptNumber(v);
}

std::string mm(const Eigen::Vector2d& v)
{
    return "(" + num(v.x()) + ", " + num(v.y()) + ") mm";
}

void sendMouse(QWidget* w, QEvent::Type type, const QPointF& px, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers)
{
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent event(type, px, w->mapToGlobal(px), button, buttons, modifiers);
    QCoreApplication::sendEvent(w, &event);
}

} // namespace

ScriptRunner::ScriptRunner(MainWindow* window, const QString& outputDir, std::ostream& out)
    : window_(window), outputDir_(outputDir), out_(out)
{
}

QString ScriptRunner::outputPath(const std::string& file) const
{
    return QDir(outputDir_).filePath(QString::fromStdString(file));
}

void ScriptRunner::settle()
{
    QApplication::processEvents();
    window_->document()->recomputeNow();
    window_->analysisViews()->checker()->checkNow();
}

void ScriptRunner::say(const ScriptStep& s, const std::string& what)
{
    out_ << "  " << s.where << " " << s.name << ": " << what << std::endl; // a watcher reads it as it comes
}

bool ScriptRunner::error(const ScriptStep& s, const std::string& what)
{
    out_ << "  " << s.where << " " << s.name << ": error: " << what << "\n";
    return false;
}

ScriptRunner::Status ScriptRunner::run(const EditScript& script, const QString& stem)
{
    if (!QDir().mkpath(outputDir_)) {
        out_ << "prehensile: cannot create the output folder " << outputDir_.toStdString() << "\n";
        return ScriptError;
    }
    if (!script.description.empty()) {
        out_ << script.description << "\n";
    }
    settle();
    for (const ScriptStep& s : script.steps) {
        if (!step(s)) {
            out_ << "prehensile: the script stopped at " << s.where << "\n";
            writeOutputs(stem);
            return ScriptError;
        }
        settle();
    }
    if (!writeOutputs(stem)) {
        return ScriptError;
    }
    out_ << "prehensile: " << script.steps.size() << " step(s), " << expectations_ << " expectation(s), " << failures_
         << " failed\n";
    return failures_ == 0 ? AllHeld : ExpectationFailed;
}

bool ScriptRunner::writeOutputs(const QString& stem)
{
    GraspDocument* doc = window_->document();
    bool ok = true;
    auto write = [&](const QString& path, const std::string& text) {
        QString why;
        if (replacesProject(path, &why) ||
            !writeBytesSafely(path, QByteArray(text.data(), static_cast<qsizetype>(text.size())), &why)) {
            out_ << "prehensile: " << why.toStdString() << "\n";
            ok = false;
            return;
        }
        out_ << "wrote " << path.toStdString() << "\n";
    };
    write(QDir(outputDir_).filePath(stem + QStringLiteral(".grasp.json")), serializeProject(doc->grasp()));
    write(QDir(outputDir_).filePath(stem + QStringLiteral(".analysis.json")),
          analysisToJson(doc->analysis(), doc->grasp()) + "\n");
    const QString png = QDir(outputDir_).filePath(stem + QStringLiteral(".png"));
    if (QString why; window_->saveScreenshot(png, &why)) {
        out_ << "wrote " << png.toStdString() << "\n";
    } else {
        out_ << "prehensile: " << why.toStdString() << "\n";
        ok = false;
    }
    return ok;
}

bool ScriptRunner::replacesProject(const QString& path, QString* why) const
{
    // The outputs of a run never replace the project it edits (a script whose stem is the
    // project's, run with the project's folder as the output folder): only a save step does.
    const QString project = window_->document()->filePath();
    if (project.isEmpty()) {
        return false;
    }
    const QFileInfo a(path);
    const QFileInfo b(project);
    const bool same =
        a.exists() ? a.canonicalFilePath() == b.canonicalFilePath() : a.absoluteFilePath() == b.absoluteFilePath();
    if (same && why != nullptr) {
        *why = QStringLiteral("not written: %1 is the project this script edits; choose another --output-dir "
                              "or script name")
                   .arg(path);
    }
    return same;
}

bool ScriptRunner::step(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    QUndoStack* stack = doc->undoStack();
    switch (s.action) {
    case ScriptAction::Drag:
        return drag(s);
    case ScriptAction::Set:
        return set(s);
    case ScriptAction::Select:
    case ScriptAction::Snap: {
        if (!selectTarget(s)) {
            return false;
        }
        const GraspRef ref = doc->selection();
        if (s.action == ScriptAction::Select) {
            say(s, s.target);
            return true;
        }
        QString why;
        auto command = SnapContactCommand::create(doc, ref, &why);
        if (!command) {
            return error(s, why.toStdString());
        }
        stack->push(command.release());
        say(s, s.target + " snapped to the outline");
        return true;
    }
    case ScriptAction::Undo:
    case ScriptAction::Redo: {
        const bool undo = s.action == ScriptAction::Undo;
        for (int k = 0; k < s.count; ++k) {
            if (undo ? !stack->canUndo() : !stack->canRedo()) {
                return error(s, "nothing left to " + s.name + " after " + std::to_string(k) + " of " +
                                    std::to_string(s.count));
            }
            const std::string text = (undo ? stack->undoText() : stack->redoText()).toStdString();
            undo ? stack->undo() : stack->redo();
            say(s, "\"" + text + "\"");
        }
        return true;
    }
    case ScriptAction::Balance: {
        QString why;
        auto command = BalanceForcesCommand::create(doc, s.minimumForce, &why);
        if (!command) {
            return error(s, why.toStdString());
        }
        stack->push(command.release());
        say(s, "forces balanced, every normal force >= " + num(s.minimumForce) + " N");
        return true;
    }
    case ScriptAction::Close: {
        QString why;
        auto command = CloseHandCommand::create(doc, s.squeeze, &why);
        if (!command) {
            return error(s, why.toStdString());
        }
        stack->push(command.release());
        say(s, s.squeeze > 0.0 ? "hand closed onto the object, squeeze " + num(s.squeeze) + " N"
                               : "hand closed onto the object");
        return true;
    }
    case ScriptAction::New:
        if (!window_->files()->newDocument()) {
            return error(s, "File > New did not open a new grasp");
        }
        say(s, "new grasp: " + doc->grasp().name);
        return true;
    case ScriptAction::NewHand: {
        const HandTemplateResult built = buildHandFromTemplate(s.hand);
        if (!built.ok()) {
            return error(s, "New Hand: no stable, layout-valid grasp: " + built.error);
        }
        if (!window_->files()->newDocumentFrom(*built.grasp, QObject::tr("New hand"))) {
            return error(s, "New Hand did not open a new grasp");
        }
        say(s, "new hand: " + doc->grasp().name + " (" + verdictName(built.verdict) + ", placement " +
                   std::to_string(built.tried) + " of those tried)");
        return true;
    }
    case ScriptAction::AddFinger: {
        if (!s.target.empty() && !selectTarget(s)) {
            return false;
        }
        const GraspRef selected = doc->selection();
        if (!window_->edits()->addFinger()) {
            return error(s, "Add Finger: the grasp has the most fingers a grasp may have");
        }
        say(s, selected.finger >= 0 ? "added the mirror image of fingers[" + std::to_string(selected.finger) + "]"
                                    : "added a finger");
        return true;
    }
    case ScriptAction::Delete: {
        if (!s.target.empty() && !selectTarget(s)) {
            return false;
        }
        const std::string what = refPath(doc->selection());
        if (!window_->edits()->removeSelected()) {
            return error(s, "Delete: nothing deletable is selected");
        }
        say(s, "deleted " + what);
        return true;
    }
    case ScriptAction::KeepClosed:
        doc->setKeepFingersClosed(s.on);
        say(s, s.on ? "fingers kept on the object" : "fingers no longer kept on the object");
        return true;
    case ScriptAction::ScaleSqueeze: {
        QString why;
        auto command = ScaleInternalForceCommand::create(doc, s.factor, &why);
        if (!command) {
            return error(s, why.toStdString());
        }
        stack->push(command.release());
        say(s, "internal force scaled by " + num(s.factor));
        return true;
    }
    case ScriptAction::Save:
    case ScriptAction::Screenshot:
    case ScriptAction::WriteAnalysis:
        return write(s);
    case ScriptAction::Expect:
        return expect(s);
    case ScriptAction::Map:
        return map(s);
    case ScriptAction::Optimise:
        return optimise(s);
    case ScriptAction::Autosave: {
        window_->startRecovery(false);
        if (!window_->autosave()->autosaveNow()) {
            return error(s, "cannot write the recovery file in " + window_->autosave()->store().folder().toStdString());
        }
        say(s, window_->document()->isModified() ? "wrote " + window_->autosave()->store().recoveryPath().toStdString()
                                                 : std::string("nothing to autosave: no unsaved changes"));
        return true;
    }
    case ScriptAction::Wait: {
        QElapsedTimer timer;
        timer.start();
        const qint64 ms = static_cast<qint64>(s.seconds * 1000.0);
        while (timer.elapsed() < ms) {
            QApplication::processEvents(QEventLoop::AllEvents, 50);
        }
        say(s, num(s.seconds) + " s");
        return true;
    }
    }
    return error(s, "unknown action");
}

bool ScriptRunner::write(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    switch (s.action) {
    case ScriptAction::Save: {
        const QString path = s.file.empty() ? doc->filePath() : outputPath(s.file);
        if (path.isEmpty()) {
            return error(s, "the project has no file yet: give \"file\"");
        }
        QString why;
        if (!doc->save(path, &why)) {
            return error(s, why.toStdString());
        }
        say(s, "saved " + path.toStdString());
        return true;
    }
    case ScriptAction::Screenshot: {
        const QString path = outputPath(s.file);
        if (QString why; !window_->saveScreenshot(path, &why)) {
            return error(s, why.toStdString());
        }
        say(s, "wrote " + path.toStdString());
        return true;
    }
    case ScriptAction::WriteAnalysis: {
        const QString path = outputPath(s.file);
        const std::string text = analysisToJson(doc->analysis(), doc->grasp()) + "\n";
        if (QString why; replacesProject(path, &why) ||
                         !writeBytesSafely(path, QByteArray(text.data(), static_cast<qsizetype>(text.size())), &why)) {
            return error(s, why.toStdString());
        }
        say(s, "wrote " + path.toStdString());
        return true;
    }
    default:
        break;
    }
    return error(s, "not a step that writes a file");
}

bool ScriptRunner::drag(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    GraspCanvas* canvas = window_->canvas();
    const GraspRef ref = parseRefPath(s.target);
    if (ref.isNone()) {
        return error(s, "target \"" + s.target +
                            "\" is not a part (object, fingers[i], fingers[i].joints[j], fingers[i].joints[j].end, "
                            "fingers[i].joints[j].contacts[k], fingers[i].contacts[k], outline.handles[k], "
                            "object.centre_of_mass)");
    }
    if (!doc->isValidRef(ref)) {
        return error(s, "target \"" + s.target + "\" names no part of this grasp");
    }
    const bool shift = s.shift || ref.kind == RefKind::LinkEnd || ref.kind == RefKind::CentreOfMass;
    // Press where the target, and nothing drawn over it, is under the mouse.
    std::optional<QPointF> press;
    GraspRef instead;
    for (double along : {0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9}) {
        const std::optional<QPointF> p = canvas->grabPoint(ref, along);
        if (!p) {
            break;
        }
        const GraspRef picked = canvas->pickAt(*p, shift);
        if (picked == ref) {
            press = p;
            break;
        }
        instead = picked;
        if (ref.kind != RefKind::Joint) {
            break;
        }
    }
    if (!press) {
        return error(s, s.target + " cannot be grabbed on the canvas: " +
                            (instead.isNone() ? std::string("it is not shown") : refPath(instead) + " lies over it"));
    }
    const ViewTransform& view = canvas->view();
    const Eigen::Vector2d from = view.toModel(*press);
    const Eigen::Vector2d to = s.byMm ? Eigen::Vector2d(from + *s.byMm / 1000.0) : Eigen::Vector2d(*s.toMm / 1000.0);
    const QPointF release = view.toPx(to);
    const Qt::KeyboardModifiers mods = shift ? Qt::ShiftModifier : Qt::NoModifier;
    const int before = doc->undoStack()->index();
    sendMouse(canvas, QEvent::MouseMove, *press, Qt::NoButton, mods);
    sendMouse(canvas, QEvent::MouseButtonPress, *press, Qt::LeftButton, mods);
    for (int k = 1; k <= s.moves; ++k) {
        const QPointF p = *press + (release - *press) * (static_cast<double>(k) / s.moves);
        sendMouse(canvas, QEvent::MouseMove, p, Qt::LeftButton, mods);
    }
    sendMouse(canvas, QEvent::MouseButtonRelease, release, Qt::NoButton, mods);
    const QUndoStack* stack = doc->undoStack();
    const std::string from_ = mm(from * 1000.0);
    const std::string to_ = mm(to * 1000.0);
    if (stack->index() == before) {
        say(s, s.target + " from " + from_ + " to " + to_ + ": no change");
    } else {
        say(s,
            s.target + " from " + from_ + " to " + to_ + ": \"" + stack->text(stack->index() - 1).toStdString() + "\"");
    }
    return true;
}

bool ScriptRunner::selectTarget(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    const GraspRef ref = parseRefPath(s.target);
    if (ref.isNone() || !doc->isValidRef(ref)) {
        return error(s, "target \"" + s.target + "\" names no part of this grasp");
    }
    doc->setSelection(ref);
    return true;
}

bool ScriptRunner::set(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    const Grasp before = doc->grasp();
    Grasp after = before;
    std::string why;
    bool outline = s.parameter == "object.outline.kind"; // an edit of the outline, not of the grasp's other values
    if (s.parameter == "object.outline.kind") {
        OutlineKind kind{};
        bool known = false;
        for (const EnumName<OutlineKind>& n : outlineKindNames) {
            if (s.text == n.name) {
                kind = n.value;
                known = true;
            }
        }
        if (!known) {
            return error(s, "object.outline.kind: expected none, circle, ellipse, stadium or rounded_polygon, got \"" +
                                s.text + "\"");
        }
        after.objectShape = outlineOfKindFor(before, kind);
    } else if (!s.value) {
        return error(s, s.parameter + ": expected a number (SI units), got \"" + s.text + "\"");
    } else {
        const ParameterResolution r = resolveParameter(after, s.parameter);
        if (!r.ok()) {
            return error(s, r.error);
        }
        if (r.outline && after.objectShape.kind == OutlineKind::None) {
            return error(s, s.parameter + ": the object has no outline (set object.outline.kind first)");
        }
        outline = r.outline;
        r.ref.setByHand(*s.value);
    }
    std::vector<GraspProblem> problems = validateGrasp(after);
    if (s.expectRefused) {
        ++expectations_;
        if (problems.empty()) {
            ++failures_;
            say(s, "FAILED: " + s.parameter + " = " + (s.value ? num(*s.value) : s.text) + " was accepted");
        } else {
            say(s, "refused as expected: " + problems.front().message);
        }
        return true;
    }
    if (!problems.empty()) {
        return error(s, "refused: " + problems.front().message);
    }
    const QString text = QObject::tr("Set %1").arg(QString::fromStdString(s.parameter));
    if (outline) {
        doc->undoStack()->push(editObjectShapeCommand(doc, before.objectShape, after.objectShape, 0, text).release());
    } else {
        doc->undoStack()->push(new ReplaceGraspCommand(doc, text, before, after));
    }
    say(s, s.parameter + " = " + (s.value ? num(*s.value) : s.text));
    return true;
}

bool ScriptRunner::expect(const ScriptStep& s)
{
    ScriptResults results;
    results.map = map_ ? &*map_ : nullptr;
    results.optimised = optimised_ ? &*optimised_ : nullptr;
    const ExpectationResult r = evaluateExpectations(s, *window_, results);
    if (!r.error.empty()) {
        return error(s, r.error);
    }
    expectations_ += static_cast<int>(r.held.size() + r.failed.size());
    failures_ += static_cast<int>(r.failed.size());
    for (const std::string& line : r.held) {
        say(s, "ok: " + line);
    }
    for (const std::string& line : r.failed) {
        say(s, "FAILED: " + line);
    }
    return true;
}

bool ScriptRunner::map(const ScriptStep& s)
{
    GraspDocument* doc = window_->document();
    const auto axis = [](const ScriptRange& r) { return MapAxis{r.path, r.from, r.to, r.steps}; };
    MapOptions options;
    options.quantity = mapQuantityFromName(s.quantity).value_or(MapQuantity::LambdaMin);
    options.followOutline = s.followOutline;
    options.reclose = s.reclose;
    options.rebalance = s.rebalance;
    StabilityMap m = stabilityMap(doc->grasp(), axis(*s.mapX), axis(*s.mapY), options);
    if (!m.ok) {
        return error(s, m.error);
    }
    if (!s.file.empty()) {
        const QString path = outputPath(s.file);
        std::ostringstream csv;
        writeMapCsv(m, csv);
        const std::string text = csv.str();
        if (QString why; replacesProject(path, &why) ||
                         !writeBytesSafely(path, QByteArray(text.data(), static_cast<qsizetype>(text.size())), &why)) {
            return error(s, why.toStdString());
        }
    }
    say(s, std::string(mapQuantityName(m.quantity)) + " over " + std::to_string(m.x.steps) + " x " +
               std::to_string(m.y.steps) + " points of " + m.x.path + " and " + m.y.path +
               (s.file.empty() ? std::string() : ", wrote " + outputPath(s.file).toStdString()));
    map_ = std::move(m);
    return true;
}

bool ScriptRunner::optimise(const ScriptStep& s)
{
    // Through the Optimise dock, as a user would: the parameters and options set in it, Run on
    // its worker thread, Apply when the best design meets every constraint.
    OptimisePanel* panel = window_->analysisViews()->optimisePanel();
    window_->analysisViews()->optimiseDock()->show();
    window_->analysisViews()->optimiseDock()->raise();
    panel->clearParameters();
    for (const ScriptRange& r : s.optimiseParameters) {
        if (!panel->addParameter(QString::fromStdString(r.path), std::pair{r.from, r.to})) {
            return error(s, panel->statusText().toStdString());
        }
    }
    OptimiseOptions options;
    options.objective = designObjectiveFromName(s.objective).value_or(DesignObjective::LambdaMin);
    options.method = optimiserMethodFromName(s.method).value_or(OptimiserMethod::Gradient);
    options.minimumNormalForce = s.minimumNormalForce;
    options.cleanLayout = s.cleanLayout;
    options.maxEvaluations = s.evaluations;
    options.steps.followOutline = s.followOutline;
    options.steps.reclose = s.reclose;
    options.steps.rebalance = s.rebalance;
    panel->setOptions(options);
    if (!panel->run()) {
        return error(s, panel->statusText().toStdString());
    }
    QElapsedTimer timer;
    timer.start();
    while (panel->runner()->running() || !panel->result()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
        if (timer.elapsed() > 600000) {
            panel->cancel();
            return error(s, "the optimisation did not end within 600 s");
        }
    }
    const OptimiseResult& r = *panel->result();
    if (!r.ok) {
        return error(s, r.error);
    }
    if (!s.file.empty()) {
        const QString path = outputPath(s.file);
        const std::string text = optimiseReport(r).dump(2) + "\n";
        if (QString why; replacesProject(path, &why) ||
                         !writeBytesSafely(path, QByteArray(text.data(), static_cast<qsizetype>(text.size())), &why)) {
            return error(s, why.toStdString());
        }
    }
    std::string line = r.message;
    if (s.apply && r.feasible && r.grasp) {
        if (!panel->apply()) {
            return error(s, "Apply refused: " + panel->statusText().toStdString());
        }
        line += "; applied";
    } else if (r.feasible) {
        line += "; not applied (apply: false)";
    }
    settle();
    say(s, line);
    optimised_ = r;
    return true;
}

} // namespace prehensile::widgets
