#pragma once

#include "panels/plots/WorkerRun.h"
#include "quality/FullLoadMargin.h"
#include "quality/LoadMargin.h"

class QTimer;

namespace prehensile::widgets {

class GraspDocument;

/// The full model's load margin (fullLoadMargin, 36 directions and the moments) of a document's
/// grasp, computed on a worker thread once the edits pause, so a drag never waits for it. Shared
/// by the Analysis panel's margin line and the margin plot (of(document)). A change of the analysis
/// makes the result stale at once (state Computing, resultChanged) and drops the run under way, so
/// a result is shown only for the analysis it was computed from.
class FullMarginRunner : public WorkerRun {
    Q_OBJECT
public:
    enum class State {
        None,      ///< no margin to compute: the grasp is not stable (the linear margin says why)
        Computing, ///< the analysis changed; the full margin of this grasp is not known yet
        Current,   ///< result() is the full margin of the current analysis
    };

    /// The runner of `document`, made on first use (a child of the document).
    static FullMarginRunner* of(GraspDocument* document);

    State state() const { return state_; }
    /// The full margin; meaningful when state() is Current.
    const FullLoadMargin& result() const { return result_; }
    /// The linear margin of the same analysis (360 directions); meaningful when state() is not None.
    const LoadMargin& linear() const { return linear_; }
    /// How long the edits must pause before the computation starts, ms (tests set 0).
    void setPause(int ms);

signals:
    /// The state or the result changed.
    void resultChanged();

private:
    explicit FullMarginRunner(GraspDocument* document);
    void analysisChanged();
    void start();

    GraspDocument* document_;
    QTimer* pause_;
    State state_ = State::None;
    FullLoadMargin result_;
    LoadMargin linear_;
};

} // namespace prehensile::widgets
