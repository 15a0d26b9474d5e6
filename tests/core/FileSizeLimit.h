#pragma once

#include <csignal>
#include <sys/resource.h>

namespace prehensile::test {

/// A disk that fills up, for every writer of this process: while an instance lives, no file may
/// grow past `bytes` (RLIMIT_FSIZE), and a write past it fails with EFBIG ("File too large")
/// instead of raising SIGXFSZ. A write that crosses the limit is cut at it, as on a full disk.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        getrlimit(RLIMIT_FSIZE, &saved_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        ok_ = setrlimit(RLIMIT_FSIZE, &limit) == 0;
    }
    ~FileSizeLimit()
    {
        setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

    bool ok() const { return ok_; } ///< the limit is in force

private:
    rlimit saved_{};
    void (*previous_)(int) = SIG_DFL;
    bool ok_ = false;
};

} // namespace prehensile::test
