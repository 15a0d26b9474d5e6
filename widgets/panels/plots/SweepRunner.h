#pragma once

#include "mechanics/ParameterSweep.h"
#include "model/Grasp.h"

#include <QObject>
#include <atomic>
#include <memory>

class QThread;

namespace prehensile::widgets {

/// Runs sweepParameter() on a worker thread so the editor stays responsive; a new start() or
/// cancel() stops the sweep that is running (it returns the points done, which are dropped).
/// finished() is emitted on the GUI thread with the result of the latest sweep only.
class SweepRunner : public QObject {
    Q_OBJECT
public:
    explicit SweepRunner(QObject* parent = nullptr);
    ~SweepRunner() override;

    void start(const Grasp& grasp, const std::string& path, double from, double to, int steps);
    void cancel();
    bool running() const { return running_; }
    /// Waits for the running sweep (tests).
    void wait();

signals:
    void finished(const prehensile::SweepResult& result);
    void runningChanged(bool running);

private:
    struct Job {
        std::atomic<bool> cancel{false};
        SweepResult result;
    };
    std::shared_ptr<Job> job_;
    QThread* thread_ = nullptr;
    int generation_ = 0;
    bool running_ = false;
};

} // namespace prehensile::widgets
