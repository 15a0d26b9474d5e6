#include "ProgressReport.h"

#include <algorithm>
#include <cmath>

namespace prehensile::cli {

ProgressReport::ProgressReport(std::ostream& out, std::string what, std::string unit, long total, bool terminal)
    : out_(out), what_(std::move(what)), unit_(std::move(unit)), total_(total), terminal_(terminal),
      start_(std::chrono::steady_clock::now())
{
}

std::string ProgressReport::duration(double seconds)
{
    const auto plural = [](long n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); };
    if (!(seconds >= 1.0)) {
        return "under a second";
    }
    if (seconds < 60.0) {
        return std::to_string(std::lround(seconds)) + " s";
    }
    if (seconds < 600.0) {
        const long s = 10 * std::lround(seconds / 10.0); // to 10 s: an estimate has no more digits
        return s % 60 == 0 ? std::to_string(s / 60) + " min"
                           : std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
    }
    if (seconds < 3600.0) {
        return std::to_string(std::lround(seconds / 60.0)) + " min";
    }
    if (seconds < 2.0 * 86400.0) {
        const long m = std::lround(seconds / 60.0);
        return std::to_string(m / 60) + " h " + std::to_string(m % 60) + " min";
    }
    return plural(std::lround(seconds / 86400.0), "day");
}

void ProgressReport::update(long done)
{
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < next_ || done >= total_) {
        return;
    }
    if (terminal_) {
        next_ = elapsed + 0.5;
    } else {
        // A line a second for ten seconds, then each gap half the time so far, up to a minute.
        next_ = elapsed + (elapsed < 10.0 ? 1.0 : std::min(60.0, 0.5 * elapsed));
    }
    std::string line = "prehensile-cli: " + what_ + ": " + std::to_string(done) + " of " + std::to_string(total_) +
                       " " + unit_ + " (" + std::to_string(static_cast<int>(100.0 * done / total_)) + " %)";
    if (done > 0) {
        line +=
            ", about " + duration(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done)) + " left";
    } else {
        line += ", no estimate of the time left yet";
    }
    line += " (Ctrl-C stops)";
    if (terminal_) {
        out_ << "\r" << line << "\033[K" << std::flush;
    } else {
        out_ << line << "\n" << std::flush;
    }
    printed_ = true;
}

void ProgressReport::finish()
{
    if (terminal_ && printed_) {
        out_ << "\n" << std::flush;
    }
    printed_ = false;
}

} // namespace prehensile::cli
