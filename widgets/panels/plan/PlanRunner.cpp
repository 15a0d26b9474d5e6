#include "panels/plan/PlanRunner.h"

namespace prehensile::widgets {

void PlanRunner::start(const Grasp& grasp, const PlanOptions& options)
{
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    auto done = std::make_shared<std::atomic<int>>(0);
    auto result = std::make_shared<PlanResult>();
    done_ = done;
    launch(
        [cancel, done, result, grasp, options] {
            PlanOptions o = options;
            o.cancel = cancel.get();
            o.done = done.get();
            *result = planGrasp(grasp, o);
        },
        [this, result] { emit finished(*result); }, cancel);
}

} // namespace prehensile::widgets
