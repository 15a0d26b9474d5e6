#pragma once

#include "design/ParameterSweep.h"
#include "model/Grasp.h"
#include "panels/plots/WorkerRun.h"

namespace prehensile::widgets {

/// Runs sweepParameter() on a worker thread (WorkerRun); finished() is emitted on the GUI thread
/// with the result of the latest sweep only.
class SweepRunner : public WorkerRun {
    Q_OBJECT
public:
    explicit SweepRunner(QObject* parent = nullptr) : WorkerRun(parent) {}

    void start(const Grasp& grasp, const std::string& path, double from, double to, int steps);

signals:
    void finished(const prehensile::SweepResult& result);
};

} // namespace prehensile::widgets
