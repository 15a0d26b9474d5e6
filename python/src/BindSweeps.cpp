// prehensile._core: sweeps, stability maps and mode energy curves.
#include "Bindings.h"

namespace prehensile::python {

void bindSweeps(py::module_& m)
{
    m.def(
        "sweep",
        [](Grasp grasp, const std::string& path, double start, double stop, int steps, bool followOutline) {
            SweepOptions options;
            options.followOutline = followOutline;
            std::atomic<bool> cancel{false};
            options.cancel = &cancel;
            SweepResult r;
            {
                const py::gil_scoped_release release;
                runInterruptibly(cancel, [&]() { r = sweepParameter(grasp, path, start, stop, steps, options); });
            }
            if (!r.ok) {
                raise("ParameterError", r.error, leadingPath(r.error).empty() ? path : leadingPath(r.error));
            }
            return sweepDict(r);
        },
        py::arg("grasp"), py::arg("path"), py::arg("start"), py::arg("stop"), py::arg("steps"), py::kw_only(),
        py::arg("follow_outline") = false,
        "analyze() with the parameter at `path` at `steps` values from start to stop (both included): a dict of "
        "value (n,), eigenvalues (n, 3), wrench (n, 3), verdict codes (n,) and zero_crossings of lambda_1. At most "
        "1,000,000 steps; Ctrl-C stops it (KeyboardInterrupt).");
    m.def(
        "stability_map",
        [](Grasp grasp, const std::tuple<std::string, double, double, int>& x,
           const std::tuple<std::string, double, double, int>& y, const std::string& quantity, bool followOutline,
           bool reclose, bool rebalance, int threads) {
            const std::optional<MapQuantity> q = mapQuantityFromName(quantity);
            if (!q) {
                raise("ParameterError",
                      "quantity: expected lambda_min, lambda_2, lambda_3, margin, epsilon or valid, got \"" + quantity +
                          "\"",
                      "quantity");
            }
            MapOptions options;
            options.quantity = *q;
            options.followOutline = followOutline;
            options.reclose = reclose;
            options.rebalance = rebalance;
            options.threads = threads;
            const MapAxis ax{std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)};
            const MapAxis ay{std::get<0>(y), std::get<1>(y), std::get<2>(y), std::get<3>(y)};
            std::atomic<bool> cancel{false};
            options.cancel = &cancel;
            StabilityMap map;
            {
                const py::gil_scoped_release release;
                runInterruptibly(cancel, [&]() { map = stabilityMap(grasp, ax, ay, options); });
            }
            if (!map.ok) {
                raise("ParameterError", map.error, leadingPath(map.error));
            }
            py::array_t<double> xs(ax.steps);
            py::array_t<double> ys(ay.steps);
            for (int i = 0; i < ax.steps; ++i) {
                xs.mutable_at(i) = ax.at(i);
            }
            for (int j = 0; j < ay.steps; ++j) {
                ys.mutable_at(j) = ay.at(j);
            }
            py::array_t<std::int8_t> verdicts({ay.steps, ax.steps});
            for (std::size_t k = 0; k < map.verdicts.size(); ++k) {
                verdicts.mutable_data()[k] = static_cast<std::int8_t>(map.verdicts[k]);
            }
            // The step that failed before a point's analysis ("" where it was analysed): its verdict
            // then reads degenerate, which the failure explains.
            py::list failures;
            for (int j = 0; j < ay.steps; ++j) {
                py::list row;
                for (int i = 0; i < ax.steps; ++i) {
                    const std::size_t k =
                        static_cast<std::size_t>(j) * static_cast<std::size_t>(ax.steps) + static_cast<std::size_t>(i);
                    row.append(mapPointFailureName(k < map.failures.size() ? map.failures[k] : MapPointFailure::None));
                }
                failures.append(row);
            }
            const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values = map.values;
            py::dict d;
            d["x"] = xs;
            d["y"] = ys;
            d["values"] = values;
            d["verdict"] = verdicts;
            d["failure"] = failures;
            d["x_unit"] = map.xUnit;
            d["y_unit"] = map.yUnit;
            d["current"] = py::make_tuple(map.currentX, map.currentY);
            return d;
        },
        py::arg("grasp"), py::arg("x"), py::arg("y"), py::kw_only(), py::arg("quantity") = "lambda_min",
        py::arg("follow_outline") = false, py::arg("reclose") = false, py::arg("rebalance") = false,
        py::arg("threads") = 0,
        "A stability map: x and y are (path, from, to, steps); values[j, i] is the quantity at (x[i], y[j]) (NaN "
        "where there is none), verdict the verdict codes, failure[j][i] the step that failed before the point's "
        "analysis "
        "(\"re-balance failed\", \"re-closing failed\", \"outline not valid\"; \"\" where it was analysed). At most "
        "1,000 steps an axis; Ctrl-C stops it after the points under way (KeyboardInterrupt).");
}

/// The module's mode_energy().
void bindModeEnergy(py::module_& m)
{
    m.def(
        "mode_energy",
        [](Grasp grasp, int mode, double amplitude, int steps, bool firstOrder) {
            if (mode < 0 || mode > 2) {
                raise("ParameterError", "mode: expected 0, 1 or 2 (lambda_1 to lambda_3), got " + std::to_string(mode),
                      "mode");
            }
            if (!(amplitude > 0.0) || !std::isfinite(amplitude)) {
                raise("ParameterError", "amplitude: expected a number > 0, got " + formatNumber(amplitude),
                      "amplitude");
            }
            if (steps < 3 || steps > 100001) {
                raise("ParameterError", "steps: expected a whole number from 3 to 100001, got " + std::to_string(steps),
                      "steps");
            }
            ModeEnergyCurve c;
            std::string noAnalysis;
            {
                py::gil_scoped_release release;
                const Analysis a = analyze(grasp);
                if (a.valid()) {
                    ModeEnergyOptions options;
                    options.firstOrder = firstOrder;
                    c = modeEnergyCurve(grasp, a, mode, amplitude, steps, options);
                } else {
                    noAnalysis = a.reason;
                }
            }
            if (!noAnalysis.empty()) {
                raise("AnalysisError", "no analysis: " + noAnalysis, "");
            }
            if (!c.ok) {
                raise("AnalysisError", c.message, "");
            }
            py::array_t<double> amp(c.points.size());
            py::array_t<double> energy(c.points.size());
            py::array_t<double> quadratic(c.points.size());
            for (std::size_t k = 0; k < c.points.size(); ++k) {
                amp.mutable_at(k) = c.points[k].amplitude;
                energy.mutable_at(k) = c.points[k].energy;
                quadratic.mutable_at(k) = c.points[k].quadratic;
            }
            py::dict d;
            d["mode"] = c.mode;
            d["eigenvalue"] = c.eigenvalue;
            d["eigenvector"] = c.eigenvector;
            d["amplitude"] = amp;
            d["energy"] = energy;
            d["quadratic"] = quadratic;
            return d;
        },
        py::arg("grasp"), py::arg("mode") = 0, py::arg("amplitude") = 1e-3, py::arg("steps") = 41, py::kw_only(),
        py::arg("first_order") = false,
        "The energy U^fs(a v_p) - U^fs(0) along eigenmode `mode` for `steps` amplitudes over [-amplitude, "
        "amplitude], with the fingers' alpha and beta minimised (or first_order), against 1/2 lambda_p a^2.");
}

} // namespace prehensile::python
