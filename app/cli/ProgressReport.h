#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace prehensile::cli {

/// The progress of a long run on stderr, with an estimate of the time left:
/// "prehensile-cli: map: 1200 of 10000 points (12 %), about 3 min 40 s left". Nothing for a run
/// that ends within a second. Then a line a second for ten seconds, and less and less often after
/// that (at most a minute apart), so that a log of a day's run stays short; on a terminal one line
/// rewritten in place, twice a second.
class ProgressReport {
public:
    /// what: the run's name ("map"); unit: what is counted ("points"); total: how many there are.
    ProgressReport(std::ostream& out, std::string what, std::string unit, long total, bool terminal);

    /// Called often (every tenth of a second, say) with the count done so far; prints when due.
    void update(long done);
    /// Ends the line on a terminal.
    void finish();

    /// A duration in words, rounded to what an estimate holds: "8 s", "4 min 10 s" (to 10 s below
    /// ten minutes), "25 min", "3 h 20 min", "12 days", "under a second".
    static std::string duration(double seconds);

private:
    std::ostream& out_;
    std::string what_;
    std::string unit_;
    long total_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
    double next_ = 1.0; ///< seconds from the start of the next line
    bool printed_ = false;
};

} // namespace prehensile::cli
