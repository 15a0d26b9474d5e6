#include "Interrupt.h"

namespace prehensile::cli {

namespace {

std::atomic<bool> stopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only set a lock-free atomic");

extern "C" void requestStop(int)
{
    stopRequested.store(true);
}

} // namespace

Interrupt::Interrupt()
{
    stopRequested.store(false);
    struct sigaction action {};
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART; // a second Ctrl-C: the default, the end
    sigaction(SIGINT, &action, &previous_);
}

Interrupt::~Interrupt()
{
    sigaction(SIGINT, &previous_, nullptr);
}

const std::atomic<bool>& Interrupt::requested()
{
    return stopRequested;
}

} // namespace prehensile::cli
