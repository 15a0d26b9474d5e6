#include "panels/plots/FullMarginRunner.h"

#include "document/GraspDocument.h"

#include <QTimer>
#include <memory>

namespace prehensile::widgets {

FullMarginRunner* FullMarginRunner::of(GraspDocument* document)
{
    auto* runner = document->findChild<FullMarginRunner*>(QString(), Qt::FindDirectChildrenOnly);
    return runner != nullptr ? runner : new FullMarginRunner(document);
}

FullMarginRunner::FullMarginRunner(GraspDocument* document)
    : WorkerRun(document), document_(document), pause_(new QTimer(this))
{
    pause_->setSingleShot(true);
    pause_->setInterval(200);
    connect(pause_, &QTimer::timeout, this, &FullMarginRunner::start);
    connect(document_, &GraspDocument::analysisChanged, this, &FullMarginRunner::analysisChanged);
    analysisChanged();
}

void FullMarginRunner::setPause(int ms)
{
    pause_->setInterval(ms);
}

void FullMarginRunner::analysisChanged()
{
    // Whatever was under way belongs to another grasp now: drop it, say so, and start again when
    // the edits pause.
    cancel();
    pause_->stop();
    const Analysis& a = document_->analysis();
    linear_ = loadMargin(document_->grasp(), a, 360);
    result_ = FullLoadMargin{};
    state_ = linear_.ok ? State::Computing : State::None;
    emit resultChanged();
    if (state_ == State::Computing) {
        pause_->start();
    }
}

void FullMarginRunner::start()
{
    auto cancelFlag = std::make_shared<std::atomic<bool>>(false);
    auto result = std::make_shared<FullLoadMargin>();
    launch(
        [result, cancelFlag, grasp = document_->grasp(), analysis = document_->analysis(), linear = linear_] {
            FullMarginOptions options;
            options.cancel = cancelFlag.get();
            try {
                *result = fullLoadMargin(grasp, analysis, linear, options);
            } catch (const std::exception& e) {
                *result = FullLoadMargin{};
                result->error = e.what();
            }
        },
        [this, result] {
            result_ = *result;
            state_ = State::Current;
            emit resultChanged();
        },
        cancelFlag);
}

} // namespace prehensile::widgets
