#include "design/GraspPlanner.h"

#include "collision/CloseHand.h"
#include "design/Halton.h"
#include "design/WorkerThreads.h"
#include "geometry/PlacedContacts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlopt.hpp>
#include <numbers>
#include <random>

namespace prehensile {

namespace {

/// The share of the candidates spent sampling the whole box, then the share spent sampling the
/// part of it where the stable (else the feasible) samples lie; the rest go to the local searches.
/// (A closed grasp is stable in a small part of the pose box, as on the paper's hand round its
/// stadium: there the best poses lie in a band of 0.8 mm of the 10 mm searched in y and 9 deg of
/// the 180 deg in theta, which 450 samples of the whole box miss one time in two.)
constexpr double sampledShare = 0.3;
constexpr double focusedShare = 0.3;
/// The first wave's starts lie this many sample spacings apart (along some axis): the best sample
/// of each of several distinct regions, so that a high narrow peak whose best sample is only fair
/// gets a search too, not only the broad hill the best samples sit on.
constexpr double firstWaveApart = 2.0;
/// Fewest candidates a local search is given: COBYLA needs n + 1 to build its first simplex and
/// some more to move.
constexpr int leastLocalBudget = 25;
/// Most local searches at once (their starts are the best distinct samples).
constexpr int mostLocalSearches = 8;
/// A local search stops when a step moves every searched value by less than this share of its range.
constexpr double localTolerance = 1e-4;
/// The initial steps of the local searches: half a sample spacing, a quarter, an eighth, a sixteenth.
constexpr std::size_t stepLevels = 4;
/// Most waves of local searches.
constexpr int mostWaves = 400;
/// The best feasible candidates whose spread sets the local searches' steps along each axis.
constexpr std::size_t bestForSpread = 20;
/// Kept grasps lie at least this share of the box apart along some axis.
constexpr double keptApart = 0.01;
/// A pad this near the outline after closing reaches it, m (closeHand's touch tolerance).
constexpr double reachTolerance = CloseHandOptions{}.touchTolerance;

/// The searched axes: x, y, theta, then the squeeze when it is searched.
struct SearchBox {
    std::array<double, 4> lower{};
    std::array<double, 4> upper{};
    std::size_t dimensions = 3;

    std::array<double, 4> valuesOf(const std::vector<double>& u) const
    {
        std::array<double, 4> v = lower;
        for (std::size_t k = 0; k < dimensions; ++k) {
            const double uk = std::clamp(u[k], 0.0, 1.0);
            v[k] = uk >= 1.0 ? upper[k] : lower[k] + uk * (upper[k] - lower[k]);
        }
        return v;
    }

    std::vector<double> shareOf(const std::array<double, 4>& v) const
    {
        std::vector<double> u(dimensions, 0.0);
        for (std::size_t k = 0; k < dimensions; ++k) {
            u[k] = upper[k] > lower[k] ? std::clamp((v[k] - lower[k]) / (upper[k] - lower[k]), 0.0, 1.0) : 0.0;
        }
        return u;
    }
};

double totalNormalForce(const Grasp& grasp)
{
    double total = 0.0;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        total += pc.contact->normalForce;
    }
    return total;
}

std::string millimetres(double metres)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.3f mm", metres * 1e3);
    return buffer;
}

std::string degrees(double radians)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.2f deg", radians * 180.0 / std::numbers::pi);
    return buffer;
}

std::string shortNumber(double v, const char* unit)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.4g %s", v, unit);
    return buffer;
}

const char* objectiveUnit(DesignObjective objective)
{
    return objective == DesignObjective::LambdaMin ? "N/m" : objective == DesignObjective::LoadMargin ? "N" : "N/N";
}

const char* objectiveWords(DesignObjective objective)
{
    return objective == DesignObjective::LambdaMin    ? "unit-free lambda_min"
           : objective == DesignObjective::LoadMargin ? "load margin"
                                                      : "epsilon L1";
}

/// The plan's shared state: the grasp, the box and the candidates evaluated.
class Planner {
public:
    Planner(const Grasp& grasp, const PlanOptions& options, const SearchBox& box, double rho, double squeeze)
        : grasp_(grasp), options_(options), box_(box), rho_(rho), squeeze_(squeeze)
    {
    }

    bool cancelled() const { return options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed); }

    PlanCandidate evaluate(const std::array<double, 4>& v, int search) const
    {
        const Pose2 pose{v[0], v[1], v[2]};
        const double squeeze = box_.dimensions == 4 ? v[3] : squeeze_;
        PlanCandidate c = evaluatePlanCandidate(grasp_, pose, squeeze, options_.objective, rho_);
        c.search = search;
        if (options_.done != nullptr) {
            options_.done->fetch_add(1, std::memory_order_relaxed);
        }
        return c;
    }

    const Grasp& grasp_;
    const PlanOptions& options_;
    const SearchBox& box_;
    double rho_;
    double squeeze_;
};

/// One local run from a sample: what it evaluated, in order. COBYLA keeps the pads' reach as a
/// constraint; Subplex (Rowan's Nelder-Mead on subspaces, which goes on past a kink of lambda_min
/// where two eigenvalues cross, as at a symmetric pose) has no constraints: a pad short of the
/// outline is penalised as an infeasible candidate is.
struct LocalSearch {
    const Planner* planner = nullptr;
    nlopt::algorithm algorithm = nlopt::LN_COBYLA;
    int search = 0;
    std::vector<PlanCandidate> evaluated;
    double lowest = std::numeric_limits<double>::infinity();
    bool wantStable = false;
    std::vector<double> lastU;

    /// The candidate at u, evaluated once for the objective and the constraint NLopt ask for there.
    const PlanCandidate& at(const std::vector<double>& u)
    {
        if (!evaluated.empty() && u == lastU) {
            return evaluated.back();
        }
        if (planner->cancelled()) {
            throw nlopt::forced_stop();
        }
        evaluated.push_back(planner->evaluate(planner->box_.valuesOf(u), search));
        lastU = u;
        return evaluated.back();
    }

    /// A candidate whose only fault may be pads short of the outline: its objective stands, and
    /// the reach constraint turns the search back.
    static bool shortOfReach(const PlanCandidate& c)
    {
        return !c.feasible && c.reachGap > reachTolerance && c.verdict != Verdict::Degenerate &&
               std::isfinite(c.objective);
    }

    double value(const std::vector<double>& u)
    {
        const PlanCandidate& c = at(u);
        const bool usable =
            (c.feasible && (c.stable || !wantStable)) || (algorithm == nlopt::LN_COBYLA && shortOfReach(c));
        if (usable) {
            const double v = std::isinf(c.objective) ? std::numeric_limits<double>::max() : c.objective;
            if (c.feasible) {
                lowest = std::min(lowest, v);
            }
            return v;
        }
        // A value below any the search has seen, so that it turns back.
        const double floor = std::isfinite(lowest) ? lowest : 0.0;
        return floor - 10.0 * (1.0 + std::abs(floor));
    }

    /// <= 0 where every pad reaches the outline: the farthest gap, mm, less the tolerance.
    double reach(const std::vector<double>& u)
    {
        const PlanCandidate& c = at(u);
        return shortOfReach(c) ? 1e3 * (c.reachGap - reachTolerance) : -1e3 * reachTolerance;
    }

    void run(const std::vector<double>& start, double startValue, int budget, const std::vector<double>& step)
    {
        lowest = startValue;
        const unsigned n = static_cast<unsigned>(start.size());
        nlopt::opt opt(algorithm, n);
        opt.set_lower_bounds(std::vector<double>(n, 0.0));
        opt.set_upper_bounds(std::vector<double>(n, 1.0));
        opt.set_max_objective([](const std::vector<double>& u, std::vector<double>&,
                                 void* data) { return static_cast<LocalSearch*>(data)->value(u); },
                              this);
        if (algorithm == nlopt::LN_COBYLA) {
            opt.add_inequality_constraint([](const std::vector<double>& u, std::vector<double>&,
                                             void* data) { return static_cast<LocalSearch*>(data)->reach(u); },
                                          this, 0.0);
        }
        opt.set_xtol_abs(localTolerance);
        opt.set_maxeval(budget);
        opt.set_initial_step(step);
        std::vector<double> u = start;
        double best = 0.0;
        try {
            opt.optimize(u, best);
        } catch (const nlopt::forced_stop&) {
        } catch (const std::exception&) {
            // Rounding or a failed step ends this search; what it evaluated stands.
        }
    }
};

/// The initial step along each axis of a wave's searches: the spread of the best feasible
/// candidates along it (a narrow band of good poses gets a short step, a long ridge a long one),
/// at most the wave's step, at least a few tolerances. `order`: the feasible candidates, best first.
std::vector<double> waveSteps(const PlanResult& result, const std::vector<int>& order, const SearchBox& box,
                              double step, int level)
{
    const std::size_t n = box.dimensions;
    std::vector<double> steps(n, step);
    const std::size_t top = std::min<std::size_t>(order.size(), bestForSpread);
    if (top >= n + 1) {
        for (std::size_t k = 0; k < n; ++k) {
            double mean = 0.0;
            double square = 0.0;
            for (std::size_t i = 0; i < top; ++i) {
                const PlanCandidate& c = result.candidates[static_cast<std::size_t>(order[i])];
                const double uk = box.shareOf({c.pose.x, c.pose.y, c.pose.theta, c.squeeze})[k];
                mean += uk;
                square += uk * uk;
            }
            mean /= static_cast<double>(top);
            const double spread = std::sqrt(std::max(0.0, square / static_cast<double>(top) - mean * mean));
            steps[k] = std::clamp(spread * std::pow(0.5, level), 4.0 * localTolerance, step);
        }
    }
    return steps;
}

/// The box the plan searches: the pose offsets about the grasp's pose, then the squeeze when
/// searched (axes not searched stay fixed at `ownSqueeze`, the grasp's own).
SearchBox searchBoxOf(const Grasp& grasp, const PlanOptions& options, double ownSqueeze)
{
    SearchBox box;
    const Pose2& p0 = grasp.objectPose;
    box.lower = {p0.x + options.lowerOffset.x, p0.y + options.lowerOffset.y, p0.theta + options.lowerOffset.theta,
                 options.squeezeLower.value_or(ownSqueeze)};
    box.upper = {p0.x + options.upperOffset.x, p0.y + options.upperOffset.y, p0.theta + options.upperOffset.theta,
                 options.squeezeUpper.value_or(ownSqueeze)};
    box.dimensions = options.squeezeLower && *options.squeezeUpper > *options.squeezeLower ? 4 : 3;
    return box;
}

/// Points first to first + count - 1 of the Halton sequence shifted by `shift` (modulo 1), as
/// values in the part [from, to] of the box (shares of each axis); point 0 is `own` (the grasp's own pose and squeeze)
/// exactly, clamped into the box (its share would round it).
std::vector<std::array<double, 4>> haltonPoints(const SearchBox& box, const std::array<double, 4>& shift, int first,
                                                int count, const std::array<double, 4>& own,
                                                const std::vector<double>& from, const std::vector<double>& to)
{
    const std::size_t n = box.dimensions;
    const std::array<int, 4> bases = haltonBases<4>();
    std::vector<std::array<double, 4>> values;
    for (int k = first; k < first + count; ++k) {
        std::vector<double> u(n);
        for (std::size_t d = 0; d < n; ++d) {
            const double h = radicalInverse(k, bases[d]) + shift[d];
            u[d] = from[d] + (h - std::floor(h)) * (to[d] - from[d]);
        }
        std::array<double, 4> v = box.valuesOf(u);
        if (k == 0) {
            for (std::size_t d = 0; d < 4; ++d) {
                v[d] = std::clamp(own[d], box.lower[d], box.upper[d]);
            }
        }
        values.push_back(v);
    }
    return values;
}

/// The part of the box (shares of each axis) that holds the stable candidates, else the feasible
/// ones, one sample `spacing` wider on each side; false when there is none.
bool stableRegion(const PlanResult& result, const SearchBox& box, double spacing, std::vector<double>& from,
                  std::vector<double>& to)
{
    const std::size_t n = box.dimensions;
    from.assign(n, 1.0);
    to.assign(n, 0.0);
    const bool anyStable = std::any_of(result.candidates.begin(), result.candidates.end(),
                                       [](const PlanCandidate& c) { return c.feasible && c.stable; });
    bool any = false;
    for (const PlanCandidate& c : result.candidates) {
        if (c.feasible && (c.stable || !anyStable)) {
            any = true;
            const std::vector<double> u = box.shareOf({c.pose.x, c.pose.y, c.pose.theta, c.squeeze});
            for (std::size_t d = 0; d < n; ++d) {
                from[d] = std::min(from[d], u[d]);
                to[d] = std::max(to[d], u[d]);
            }
        }
    }
    for (std::size_t d = 0; d < n; ++d) {
        from[d] = std::max(0.0, from[d] - spacing);
        to[d] = std::min(1.0, to[d] + spacing);
    }
    return any;
}

/// Whether the point u (shares of the box) is at least `distance` from every point of `from`
/// along some axis.
bool apartFromAll(const std::vector<double>& u, const std::vector<std::vector<double>>& from, double distance)
{
    return std::all_of(from.begin(), from.end(), [&](const std::vector<double>& v) {
        double d = 0.0;
        for (std::size_t k = 0; k < u.size() && k < v.size(); ++k) {
            d = std::max(d, std::abs(u[k] - v[k]));
        }
        return d >= distance;
    });
}

/// Up to `wanted` starts for a wave's searches, best first from `order`: each at least `step` (in
/// shares of the box, along some axis) from the starts of this step before (`used`) and from each
/// other. Sets their candidates' indices and their points in the box.
void chooseStarts(const PlanResult& result, const std::vector<int>& order, const SearchBox& box, double step,
                  int wanted, const std::vector<std::vector<double>>& used, std::vector<int>& starts,
                  std::vector<std::vector<double>>& chosen)
{
    for (int i : order) {
        if (static_cast<int>(starts.size()) >= wanted) {
            break;
        }
        const PlanCandidate& c = result.candidates[static_cast<std::size_t>(i)];
        std::vector<double> u = box.shareOf({c.pose.x, c.pose.y, c.pose.theta, c.squeeze});
        if (apartFromAll(u, used, step) && apartFromAll(u, chosen, step)) {
            starts.push_back(i);
            chosen.push_back(std::move(u));
        }
    }
}

/// The feasible candidates best first (result.ranking), and the best few of them apart from each
/// other (result.kept), each closed on the object again (result.grasps).
void rankAndKeep(const Grasp& grasp, const PlanOptions& options, const SearchBox& box, double rho, PlanResult& result)
{
    for (const PlanCandidate& c : result.candidates) {
        if (c.feasible) {
            result.ranking.push_back(c.index);
        }
    }
    std::sort(result.ranking.begin(), result.ranking.end(), [&](int a, int b) {
        return betterCandidate(result.candidates[static_cast<std::size_t>(a)],
                               result.candidates[static_cast<std::size_t>(b)]);
    });
    // The best few, each apart from those kept before it by 1 % of the box along some axis: the
    // candidates a local search found beside each other are one grasp.
    std::vector<std::vector<double>> keptAt;
    for (int i : result.ranking) {
        if (static_cast<int>(result.kept.size()) >= options.keep) {
            break;
        }
        const PlanCandidate& c = result.candidates[static_cast<std::size_t>(i)];
        std::vector<double> u = box.shareOf({c.pose.x, c.pose.y, c.pose.theta, c.squeeze});
        if (!apartFromAll(u, keptAt, keptApart)) {
            continue;
        }
        Grasp closed;
        evaluatePlanCandidate(grasp, c.pose, c.squeeze, options.objective, rho, &closed);
        result.kept.push_back(i);
        result.grasps.push_back(std::move(closed));
        keptAt.push_back(std::move(u));
    }
}

/// The plan's message: how many candidates, how many of them valid and stable, and the best.
void describePlan(const PlanOptions& options, PlanResult& result)
{
    const int count = static_cast<int>(result.candidates.size());
    const auto stableCount = std::count_if(result.ranking.begin(), result.ranking.end(), [&](int i) {
        return result.candidates[static_cast<std::size_t>(i)].stable;
    });
    const std::string counted = std::to_string(count) + " candidates, " + std::to_string(result.ranking.size()) +
                                " closed, balanced and laid out without error, " + std::to_string(stableCount) +
                                " of them stable";
    if (result.cancelled) {
        result.message = "cancelled after " + counted;
        return;
    }
    if (result.ranking.empty() || !result.candidates[static_cast<std::size_t>(result.ranking.front())].stable) {
        const auto closest = std::min_element(result.candidates.begin(), result.candidates.end(), betterCandidate);
        result.message =
            "no stable valid grasp in " + counted +
            (closest != result.candidates.end() && !closest->violation.empty()
                 ? "; the best candidate: " + closest->violation
                 : std::string(closest != result.candidates.end()
                                   ? "; the best candidate is " + std::string(verdictName(closest->verdict))
                                   : ""));
        return;
    }
    const PlanCandidate& best = result.candidates[static_cast<std::size_t>(result.ranking.front())];
    result.found = true;
    result.message = std::string(objectiveWords(options.objective)) + " " +
                     shortNumber(best.objective, objectiveUnit(options.objective)) + " with the object at x " +
                     millimetres(best.pose.x) + ", y " + millimetres(best.pose.y) + ", theta " +
                     degrees(best.pose.theta) + " and a squeeze of " + shortNumber(best.squeeze, "N") +
                     ", the best of " + counted;
}

} // namespace

PlanResult planGrasp(const Grasp& grasp, const PlanOptions& options)
{
    PlanResult result;
    result.objective = options.objective;
    if (std::string why = planInputError(grasp, options); !why.empty()) {
        result.error = why;
        return result;
    }
    result.ok = true;
    const double rho = planCharacteristicLength(grasp, options);
    result.characteristicLength = rho;
    const double ownSqueeze = totalNormalForce(grasp);

    const SearchBox box = searchBoxOf(grasp, options, ownSqueeze);
    const Pose2& p0 = grasp.objectPose;
    const double squeeze = options.squeezeLower ? std::clamp(ownSqueeze, box.lower[3], box.upper[3]) : ownSqueeze;
    const Planner planner(grasp, options, box, rho, squeeze);
    const std::size_t n = box.dimensions;

    // Samples: the grasp's own pose (clamped into the box), then the shifted Halton points.
    const int sampled = std::max(1, static_cast<int>(std::ceil(sampledShare * options.candidates)));
    std::mt19937 random(options.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::array<double, 4> shift{};
    for (double& s : shift) {
        s = unit(random);
    }
    int nextPoint = 0; // of the shifted Halton sequence; point 0 is the grasp's own pose
    // Evaluates the next `count` points of the sequence on the worker threads, appended in order;
    // they fill the part [from, to] of the box (shares of each axis).
    const std::vector<double> whole0(n, 0.0);
    const std::vector<double> whole1(n, 1.0);
    const auto sample = [&](int count, const std::vector<double>& from, const std::vector<double>& to) {
        const std::size_t first = result.candidates.size();
        const std::vector<std::array<double, 4>> values =
            haltonPoints(box, shift, nextPoint, count, {p0.x, p0.y, p0.theta, squeeze}, from, to);
        nextPoint += count;
        std::vector<PlanCandidate> samples(values.size());
        std::vector<char> evaluated(values.size(), 0);
        std::atomic<std::size_t> next{0};
        runOnThreads(options.threads, values.size(), [&]() {
            for (std::size_t i = next.fetch_add(1); i < values.size(); i = next.fetch_add(1)) {
                if (planner.cancelled()) {
                    return;
                }
                samples[i] = planner.evaluate(values[i], -1);
                evaluated[i] = 1;
            }
        });
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (evaluated[i] != 0) {
                samples[i].index = static_cast<int>(result.candidates.size());
                result.candidates.push_back(std::move(samples[i]));
            }
        }
        result.cancelled = planner.cancelled();
        return result.candidates.size() - first;
    };
    sample(sampled, whole0, whole1);
    // Nothing feasible to search from: the rest sample the box too.
    if (std::none_of(result.candidates.begin(), result.candidates.end(),
                     [](const PlanCandidate& c) { return c.feasible; })) {
        sample(options.candidates - sampled, whole0, whole1);
    }
    // Then the part of the box that holds the stable samples, more densely.
    const double spacing = std::pow(static_cast<double>(sampled), -1.0 / static_cast<double>(n));
    const int focused = static_cast<int>(std::ceil(focusedShare * options.candidates));
    if (std::vector<double> from, to; !result.cancelled &&
                                      static_cast<int>(result.candidates.size()) + focused <= options.candidates &&
                                      stableRegion(result, box, spacing, from, to)) {
        sample(focused, from, to);
    }

    // Local searches in waves: each from the best feasible candidates so far (one search per
    // thread), with half the initial step of the wave before, in a cycle of four steps (COBYLA
    // ends when its trust region shrinks; a restart from where it ended moves on along a ridge).
    // A start lies at least its step from the starts of that step before. A wave spends at most
    // half of what is left, the last all of it.
    std::array<std::vector<std::vector<double>>, stepLevels> used;
    int searchCount = 0;
    for (int wave = 0, idle = 0; !result.cancelled && idle < stepLevels && wave < mostWaves; ++wave) {
        const int level = wave % stepLevels;
        const double step = 0.5 * spacing * std::pow(0.5, level);
        const int left = options.candidates - static_cast<int>(result.candidates.size());
        if (left < leastLocalBudget) {
            break;
        }
        std::vector<int> order;
        for (const PlanCandidate& c : result.candidates) {
            if (c.feasible) {
                order.push_back(c.index);
            }
        }
        std::sort(order.begin(), order.end(), [&](int a, int b) {
            return betterCandidate(result.candidates[static_cast<std::size_t>(a)],
                                   result.candidates[static_cast<std::size_t>(b)]);
        });
        const std::vector<double> steps = waveSteps(result, order, box, step, level);
        const bool lastWave = left < 4 * leastLocalBudget;
        const int wanted = lastWave ? 1 : std::clamp(left / (8 * leastLocalBudget), 1, mostLocalSearches);
        std::vector<int> starts;
        std::vector<std::vector<double>> chosen;
        chooseStarts(result, order, box, wave == 0 ? firstWaveApart * spacing : step, wanted,
                     used[static_cast<std::size_t>(level)], starts, chosen);
        if (starts.empty()) {
            ++idle; // every good candidate is near a start of this step: try the next
            continue;
        }
        idle = 0;
        used[static_cast<std::size_t>(level)].insert(used[static_cast<std::size_t>(level)].end(), chosen.begin(),
                                                     chosen.end());
        const bool wantStable = result.candidates[static_cast<std::size_t>(order.front())].stable;
        const int spend = lastWave ? left : left / 2;
        const int count = static_cast<int>(starts.size());
        std::vector<LocalSearch> searches(starts.size());
        std::atomic<std::size_t> nextSearch{0};
        runOnThreads(options.threads, starts.size(), [&]() {
            for (std::size_t s = nextSearch.fetch_add(1); s < starts.size(); s = nextSearch.fetch_add(1)) {
                const int budget = spend / count + (s + 1 == starts.size() ? spend % count : 0);
                LocalSearch& search = searches[s];
                search.planner = &planner;
                search.algorithm = wave % 2 == 0 ? nlopt::LN_COBYLA : nlopt::LN_SBPLX;
                search.search = searchCount + static_cast<int>(s);
                search.wantStable = wantStable;
                const PlanCandidate& from = result.candidates[static_cast<std::size_t>(starts[s])];
                search.run(chosen[s], from.objective, budget, steps);
            }
        });
        searchCount += count;
        for (LocalSearch& s : searches) {
            for (PlanCandidate& c : s.evaluated) {
                c.index = static_cast<int>(result.candidates.size());
                result.candidates.push_back(std::move(c));
            }
        }
        result.cancelled = planner.cancelled();
    }

    // What the local searches left (every start near one before, or a search that ended early)
    // samples the box further.
    if (const int left = options.candidates - static_cast<int>(result.candidates.size());
        left > 0 && !result.cancelled) {
        sample(left, whole0, whole1);
    }

    rankAndKeep(grasp, options, box, rho, result);
    describePlan(options, result);
    return result;
}

} // namespace prehensile
