#pragma once

#include <atomic>
#include <csignal>

namespace prehensile::cli {

/// Ctrl-C (SIGINT) as a request to stop, for as long as the object lives: the first one sets
/// requested(), which a long computation reads as its cancel flag; the handler is then the
/// default again, so a second Ctrl-C ends the process at once. One at a time.
class Interrupt {
public:
    Interrupt();
    ~Interrupt();
    Interrupt(const Interrupt&) = delete;
    Interrupt& operator=(const Interrupt&) = delete;

    /// The flag the handler sets (lock-free, so a signal handler may set it).
    static const std::atomic<bool>& requested();

private:
    struct sigaction previous_ {};
};

} // namespace prehensile::cli
