#include "design/Evaluate.h"

#include "design/DesignLoop.h"
#include "mechanics/Actuation.h"

#include "collision/LayoutFinding.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>

namespace prehensile {

namespace {

struct OutputName {
    EvaluateOutput output;
    const char* name;
    int columns;
};

constexpr std::array<OutputName, 11> outputNames{{{EvaluateOutput::Eigenvalues, "eigenvalues", 3},
                                                  {EvaluateOutput::Verdict, "verdict", 1},
                                                  {EvaluateOutput::InEquilibrium, "in_equilibrium", 1},
                                                  {EvaluateOutput::Wrench, "wrench", 3},
                                                  {EvaluateOutput::Stiffness, "stiffness", 9},
                                                  {EvaluateOutput::Eigenvectors, "eigenvectors", 9},
                                                  {EvaluateOutput::Digits, "digits", 1},
                                                  {EvaluateOutput::MinimumForce, "min_normal_force", 1},
                                                  {EvaluateOutput::Margin, "margin", 1},
                                                  {EvaluateOutput::Epsilon, "epsilon", 1},
                                                  {EvaluateOutput::Valid, "valid", 1}}};

constexpr double none = std::numeric_limits<double>::quiet_NaN();

/// Designs handed to a thread at a time: large enough that the shared counter costs nothing
/// against a block's analyses, small enough that two threads finish together.
constexpr std::size_t blockRows = 256;

double smallestNormalForce(const Grasp& given)
{
    std::optional<Grasp> computed;
    const Grasp& g = graspWithActualForces(given, computed); // an actuated finger's forces are computed
    double smallest = std::numeric_limits<double>::infinity();
    for (const Finger& f : g.fingers) {
        for (const Contact& c : f.baseContacts) {
            smallest = std::min(smallest, c.normalForce);
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                smallest = std::min(smallest, c.normalForce);
            }
        }
    }
    return std::isfinite(smallest) ? smallest : none;
}

/// Why the designs cannot be evaluated (the values' count or a value, a path, the threads),
/// naming the field; empty when they can.
std::string checkEvaluation(const Grasp& grasp, const std::vector<std::string>& paths, std::span<const double> values,
                            const EvaluateOptions& options)
{
    const std::size_t p = paths.size();
    if (p == 0 && !values.empty()) {
        return "values: no parameter paths were given, but " + std::to_string(values.size()) + " values";
    }
    if (p > 0 && values.size() % p != 0) {
        return "values: " + std::to_string(values.size()) + " values are not a whole number of rows of " +
               std::to_string(p) + " (one per path)";
    }
    if (const std::string why = checkDesignParameters(grasp, paths, options.steps); !why.empty()) {
        return why;
    }
    if (options.threads < 0) {
        return "threads: expected 0 (one per hardware thread) or more, got " + std::to_string(options.threads);
    }
    const std::size_t rows = p == 0 ? 0 : values.size() / p;
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < p; ++k) {
            if (const double v = values[r * p + k]; !std::isfinite(v)) {
                return "values[" + std::to_string(r) + ", " + std::to_string(k) + "] (" + paths[k] +
                       "): expected a finite number, got " + formatNumber(v);
            }
        }
    }
    return {};
}

} // namespace

const char* evaluateOutputName(EvaluateOutput output)
{
    return outputNames[static_cast<std::size_t>(output)].name;
}

std::optional<EvaluateOutput> evaluateOutputFromName(std::string_view name)
{
    for (const OutputName& o : outputNames) {
        if (name == o.name) {
            return o.output;
        }
    }
    return std::nullopt;
}

std::string evaluateOutputNames()
{
    std::string out;
    for (const OutputName& o : outputNames) {
        out += (out.empty() ? "" : ", ") + std::string(o.name);
    }
    return out;
}

int evaluateOutputColumns(EvaluateOutput output)
{
    return outputNames[static_cast<std::size_t>(output)].columns;
}

EvaluateResult evaluateDesigns(const Grasp& grasp, const std::vector<std::string>& paths,
                               std::span<const double> values, const EvaluateOptions& options)
{
    EvaluateResult result;
    if (std::string why = checkEvaluation(grasp, paths, values, options); !why.empty()) {
        result.error = std::move(why);
        return result;
    }
    const std::size_t p = paths.size();
    const std::size_t rows = p == 0 ? 0 : values.size() / p;
    result.rows = rows;
    result.values.resize(outputNames.size());
    std::array<bool, outputNames.size()> wanted{};
    for (EvaluateOutput o : options.outputs) {
        const auto at = static_cast<std::size_t>(o);
        wanted[at] = true;
        // A design without an analysis is not valid; its other outputs are unknown.
        result.values[at].setConstant(static_cast<Eigen::Index>(rows), evaluateOutputColumns(o),
                                      o == EvaluateOutput::Valid || o == EvaluateOutput::InEquilibrium ? 0.0 : none);
    }
    result.verdicts.assign(rows, static_cast<std::int8_t>(Verdict::Degenerate));

    std::mutex errorsMutex;
    std::vector<EvaluateRowError> rowErrors;
    // A design refused for a value the model does not accept: the first by row wins.
    std::atomic<std::size_t> firstInvalid{rows};
    const auto put = [&result, &wanted](EvaluateOutput o, std::size_t r, auto&& row) {
        if (wanted[static_cast<std::size_t>(o)]) {
            result.values[static_cast<std::size_t>(o)].row(static_cast<Eigen::Index>(r)) = row;
        }
    };
    const auto putScalar = [&result, &wanted](EvaluateOutput o, std::size_t r, double v) {
        if (wanted[static_cast<std::size_t>(o)]) {
            result.values[static_cast<std::size_t>(o)](static_cast<Eigen::Index>(r), 0) = v;
        }
    };
    const auto noteInvalid = [&firstInvalid](std::size_t r) {
        std::size_t seen = firstInvalid.load();
        while (r < seen && !firstInvalid.compare_exchange_weak(seen, r)) {
        }
    };
    // Re-closing and re-balancing move values other than the parameters: a fresh copy per
    // design, as a map does, so that each starts from the grasp given.
    DesignLoopOptions loop;
    loop.designs = rows;
    loop.blockSize = blockRows;
    loop.fresh = options.steps.reclose || options.steps.rebalance;
    loop.threads = options.threads;
    loop.cancel = options.cancel;
    AnalysisOptions analysisOptions;
    analysisOptions.sensitivities = false;
    const auto analyseDesign = [&](std::size_t r, DesignWorkspace& w, Analysis& a,
                                   std::vector<EvaluateRowError>& mine) {
        std::optional<Grasp> moved;
        std::string why;
        bool invalidValue = false;
        const Grasp* g = w.apply(values.subspan(r * p, p), options.steps, moved, &why, &invalidValue);
        if (g == nullptr) {
            if (invalidValue && options.refuseInvalidValues) {
                noteInvalid(r);
            }
            mine.push_back({r, why});
            return;
        }
        analyzeInto(*g, analysisOptions, a);
        result.verdicts[r] = static_cast<std::int8_t>(a.verdict);
        if (!a.valid()) {
            const bool refused = !a.problems.empty() && a.problems.front().kind == ProblemKind::InvalidValue;
            if (refused && options.refuseInvalidValues) {
                noteInvalid(r);
            }
            mine.push_back({r, a.reason});
            return;
        }
        put(EvaluateOutput::Eigenvalues, r, a.eigenvalues.transpose());
        putScalar(EvaluateOutput::InEquilibrium, r, a.inEquilibrium ? 1.0 : 0.0);
        put(EvaluateOutput::Wrench, r, a.wrench.transpose());
        if (wanted[static_cast<std::size_t>(EvaluateOutput::Stiffness)]) {
            const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> h = a.stiffness;
            put(EvaluateOutput::Stiffness, r, Eigen::Map<const Eigen::Matrix<double, 1, 9>>(h.data()));
        }
        if (wanted[static_cast<std::size_t>(EvaluateOutput::Eigenvectors)]) {
            const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> v = a.eigenvectors;
            put(EvaluateOutput::Eigenvectors, r, Eigen::Map<const Eigen::Matrix<double, 1, 9>>(v.data()));
        }
        putScalar(EvaluateOutput::Digits, r, a.accuracy.digits);
        putScalar(EvaluateOutput::MinimumForce, r, smallestNormalForce(*g));
        if (wanted[static_cast<std::size_t>(EvaluateOutput::Margin)]) {
            const LoadMargin m = loadMargin(*g, a, 360);
            putScalar(EvaluateOutput::Margin, r, m.ok ? m.weakest.margin : none);
        }
        if (wanted[static_cast<std::size_t>(EvaluateOutput::Epsilon)]) {
            putScalar(EvaluateOutput::Epsilon, r, graspQuality(*g).epsilonL1);
        }
        if (wanted[static_cast<std::size_t>(EvaluateOutput::Valid)]) {
            const bool valid = graspValid(a.stable(), summarizeLayout(checkLayout(*g)));
            putScalar(EvaluateOutput::Valid, r, valid ? 1.0 : 0.0);
        }
    };
    const auto mergeErrors = [&errorsMutex, &rowErrors](std::vector<EvaluateRowError>& mine) {
        const std::lock_guard<std::mutex> lock(errorsMutex);
        rowErrors.insert(rowErrors.end(), mine.begin(), mine.end());
    };
    struct Visitor {
        const decltype(analyseDesign)& design;
        const decltype(mergeErrors)& merge;
        const EvaluateOptions& options;
        Analysis a; // one per thread, its storage reused from design to design
        std::vector<EvaluateRowError> mine;
        void operator()(std::size_t r, DesignWorkspace& w) { design(r, w, a, mine); }
        void blockDone(std::size_t first, std::size_t end) const
        {
            if (options.done != nullptr) {
                options.done->fetch_add(end - first);
            }
        }
        void finish() { merge(mine); }
    };
    const bool cancelled = forEachDesign(grasp, paths, loop, [&] {
        return Visitor{analyseDesign, mergeErrors, options, Analysis{}, {}};
    });
    std::sort(rowErrors.begin(), rowErrors.end(),
              [](const EvaluateRowError& a, const EvaluateRowError& b) { return a.row < b.row; });
    result.rowErrors = std::move(rowErrors);
    result.cancelled = cancelled;
    if (wanted[static_cast<std::size_t>(EvaluateOutput::Verdict)]) {
        auto& column = result.values[static_cast<std::size_t>(EvaluateOutput::Verdict)];
        for (std::size_t r = 0; r < rows; ++r) {
            column(static_cast<Eigen::Index>(r), 0) = result.verdicts[r];
        }
    }
    if (const std::size_t bad = firstInvalid.load(); bad < rows) {
        const auto at = std::find_if(result.rowErrors.begin(), result.rowErrors.end(),
                                     [bad](const EvaluateRowError& e) { return e.row == bad; });
        result.error = "row " + std::to_string(bad) + ": " + (at != result.rowErrors.end() ? at->message : "");
        return result;
    }
    result.ok = !result.cancelled;
    if (result.cancelled) {
        result.error = "cancelled";
    }
    return result;
}

} // namespace prehensile
