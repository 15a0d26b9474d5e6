#pragma once

#include "design/DesignPoint.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

/// What evaluateDesigns computes for each design (docs/python.md lists them).
enum class EvaluateOutput {
    Eigenvalues,   ///< N x 3, ascending (+inf where rigid surfaces immobilise at first order)
    Verdict,       ///< N, the Verdict as its integer value
    InEquilibrium, ///< N, 1 where G^fs = 0 within the verdict's tolerance
    Wrench,        ///< N x 3, G^fs
    Stiffness,     ///< N x 9, H^fs row by row
    Eigenvectors,  ///< N x 9, the 3 x 3 matrix row by row: column p is the unit vector of eigenvalue p
    Digits,        ///< N, significant digits of H^fs (AnalysisAccuracy::digits)
    MinimumForce,  ///< N, the smallest normal force of the design, N
    Margin,        ///< N, the load margin's weakest force, N (NaN where the grasp is not stable)
    Epsilon,       ///< N, Ferrari and Canny's epsilon L1 (0 without force closure)
    Valid          ///< N, 1 where the grasp is stable and its layout has no error (checkLayout)
};

/// "eigenvalues", "verdict", "in_equilibrium", "wrench", "stiffness", "eigenvectors", "digits",
/// "min_normal_force", "margin", "epsilon", "valid".
const char* evaluateOutputName(EvaluateOutput output);
std::optional<EvaluateOutput> evaluateOutputFromName(std::string_view name);
/// Every output's name, in the order of the enum (for messages and help).
std::string evaluateOutputNames();
/// How many columns the output has per design (3, 9 or 1).
int evaluateOutputColumns(EvaluateOutput output);

struct EvaluateOptions {
    DesignSteps steps;
    std::vector<EvaluateOutput> outputs{EvaluateOutput::Eigenvalues, EvaluateOutput::Verdict};
    /// Worker threads; 0: one per hardware thread. The values do not depend on it.
    int threads = 0;
    /// true: a design with a value the model refuses (a negative stiffness, kappa_o + kappa_f <= 0)
    /// fails the whole evaluation, naming the row, the path and the value; false: that design is
    /// degenerate (verdict Degenerate, NaN outputs) and its reason is in EvaluateResult::rowErrors.
    bool refuseInvalidValues = true;
    /// Checked between designs; when it reads true the evaluation stops (cancelled).
    const std::atomic<bool>* cancel = nullptr;
    /// Incremented as designs are done, for a progress bar.
    std::atomic<std::size_t>* done = nullptr;
};

/// One design without an analysis, and why.
struct EvaluateRowError {
    std::size_t row = 0;
    std::string message;
};

/// The outputs asked for, one row per design; an output not asked for has no rows.
struct EvaluateResult {
    bool ok = false;
    bool cancelled = false;
    std::string error; ///< a bad path, value or option, naming it (and the row)
    std::size_t rows = 0;
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    /// Per output (indexed by the enum's value), rows x evaluateOutputColumns; empty when not asked.
    std::vector<Rows> values;
    /// The verdicts as their integer values (always filled).
    std::vector<std::int8_t> verdicts;
    /// Designs whose steps failed (a hand that cannot close on it, forces that cannot balance) or
    /// that are degenerate, with why; ascending rows.
    std::vector<EvaluateRowError> rowErrors;
    const Rows& output(EvaluateOutput o) const { return values[static_cast<std::size_t>(o)]; }
};

/// Evaluates `rows` designs of the grasp: design r has the parameter at paths[k] set to
/// values[r * paths.size() + k] (row-major, as numpy's C order), then the options' steps, then
/// analyze() without sensitivities and the outputs. Each design starts from the grasp given, so a
/// design's outputs equal analyze() of that grasp with its values set (a sweep's or a map's point)
/// whatever the thread count. Rows are shared between threads in blocks. Safe to call from any
/// thread; reads only its arguments.
EvaluateResult evaluateDesigns(const Grasp& grasp, const std::vector<std::string>& paths,
                               std::span<const double> values, const EvaluateOptions& options = {});

} // namespace prehensile
