#include "panels/plots/SweepRunner.h"

#include <QThread>

namespace prehensile::widgets {

SweepRunner::SweepRunner(QObject* parent) : QObject(parent) {}

SweepRunner::~SweepRunner()
{
    cancel();
    wait();
}

void SweepRunner::start(const Grasp& grasp, const std::string& path, double from, double to, int steps)
{
    cancel();
    auto job = std::make_shared<Job>();
    job_ = job;
    const int generation = ++generation_;
    QThread* thread = QThread::create([job, grasp, path, from, to, steps] {
        SweepOptions options;
        options.followOutline = true;
        options.cancel = &job->cancel;
        job->result = sweepParameter(grasp, path, from, to, steps, options);
    });
    connect(thread, &QThread::finished, this, [this, thread, job, generation] {
        if (thread_ == thread) {
            thread_ = nullptr;
        }
        thread->deleteLater();
        if (generation != generation_) {
            return; // superseded or cancelled
        }
        running_ = false;
        emit runningChanged(false);
        if (!job->result.cancelled) {
            emit finished(job->result);
        }
    });
    thread_ = thread;
    running_ = true;
    emit runningChanged(true);
    thread->start(QThread::LowPriority);
}

void SweepRunner::cancel()
{
    if (job_) {
        job_->cancel = true;
    }
    if (running_) {
        ++generation_;
        running_ = false;
        emit runningChanged(false);
    }
}

void SweepRunner::wait()
{
    if (thread_ != nullptr) {
        thread_->wait();
    }
}

} // namespace prehensile::widgets
