#include "commands/DocumentCommand.h"

#include "collision/CloseHand.h"
#include "document/GraspDocument.h"

namespace prehensile::widgets {

namespace {

void setFingers(GraspDocument* document, const std::vector<Finger>& fingers)
{
    Grasp g = document->grasp();
    g.fingers = fingers;
    document->replaceGrasp(g);
}

} // namespace

void DocumentCommand::redoKeepingClosed(const std::function<void()>& change)
{
    if (fingersAfter_) {
        change(); // a redo after an undo: exactly the fingers the command left
        setFingers(document_, *fingersAfter_);
        return;
    }
    const bool keep = document_->keepsFingersClosed();
    if (keep && !fingersBefore_) {
        fingersBefore_ = document_->grasp().fingers;
    }
    change();
    if (!keep) {
        return;
    }
    const CloseHandResult kept = keepFingersClosed(document_->grasp());
    if (kept.ok()) {
        setFingers(document_, kept.grasp->fingers);
        // Nothing changes without the status bar saying which.
        document_->reportKeepClosedChanges(QString::fromStdString(
            (kept.fellBack ? "closed again; changed " : "changed ") + describeChanges(kept.changed)));
    } else {
        document_->reportKeepClosedProblem(QString::fromStdString(kept.problems.front()));
    }
    fingersAfter_ = document_->grasp().fingers;
}

void DocumentCommand::undoKeepingClosed(const std::function<void()>& change)
{
    if (fingersBefore_) {
        setFingers(document_, *fingersBefore_);
    }
    change();
}

void DocumentCommand::mergeKeptFingers(const DocumentCommand& other)
{
    if (!fingersBefore_ && other.fingersBefore_) {
        fingersBefore_ = other.fingersBefore_;
    }
    if (fingersBefore_) {
        fingersAfter_ = document_->grasp().fingers;
    }
}

} // namespace prehensile::widgets
