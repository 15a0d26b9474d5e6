#pragma once

#include "design/GraspPlanner.h"
#include "model/Grasp.h"
#include "panels/plots/WorkerRun.h"

#include <atomic>
#include <memory>

namespace prehensile::widgets {

/// Runs planGrasp() on a worker thread (WorkerRun): finished() is emitted on the GUI thread with
/// the result of the latest run only; done() counts the candidates closed so far, for a progress
/// line. Cancel stops the plan at its next candidate.
class PlanRunner : public WorkerRun {
    Q_OBJECT
public:
    explicit PlanRunner(QObject* parent = nullptr) : WorkerRun(parent) {}

    void start(const Grasp& grasp, const PlanOptions& options);
    int done() const { return done_ ? done_->load() : 0; }

signals:
    void finished(const prehensile::PlanResult& result);

private:
    std::shared_ptr<std::atomic<int>> done_;
};

} // namespace prehensile::widgets
