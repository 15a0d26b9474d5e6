// prehensile._core: batch evaluation of many designs.
#include "Bindings.h"

namespace prehensile::python {

void bindEvaluate(py::module_& m)
{
    m.def(
        "evaluate",
        [](Grasp grasp, const std::vector<std::string>& paths,
           py::array_t<double, py::array::c_style | py::array::forcecast> values,
           const std::vector<std::string>& outputNames, bool followOutline, bool reclose, bool rebalance, int threads,
           const std::string& invalid) {
            if (values.ndim() != 2 && !(values.ndim() == 1 && paths.size() == 1)) {
                raise("ParameterError",
                      "values: expected an (N, " + std::to_string(paths.size()) +
                          ") array (a row per design, a column "
                          "per path), got " +
                          std::to_string(values.ndim()) + " dimensions",
                      "values");
            }
            if (values.ndim() == 2 && static_cast<std::size_t>(values.shape(1)) != paths.size()) {
                raise("ParameterError",
                      "values: expected " + std::to_string(paths.size()) + " columns (one per path), got " +
                          std::to_string(values.shape(1)),
                      "values");
            }
            if (invalid != "raise" && invalid != "mark") {
                raise("ParameterError", "invalid: expected \"raise\" or \"mark\", got \"" + invalid + "\"", "invalid");
            }
            EvaluateOptions options;
            options.steps = {followOutline, reclose, rebalance};
            options.outputs = outputsFrom(outputNames);
            options.threads = threads;
            options.refuseInvalidValues = invalid == "raise";
            if (threads < 0 || threads > 256) {
                raise("ParameterError",
                      "threads: expected 0 (one per hardware thread) to 256, got " + std::to_string(threads),
                      "threads");
            }
            const std::span<const double> data(values.data(), static_cast<std::size_t>(values.size()));
            EvaluateResult r;
            {
                // A large batch can be interrupted (Ctrl-C); a small one (under ~10 ms) just runs.
                std::atomic<bool> cancel{false};
                options.cancel = &cancel;
                const py::gil_scoped_release release;
                const std::size_t rows = paths.empty() ? 0 : data.size() / paths.size();
                if (rows < 4096) {
                    r = evaluateDesigns(grasp, paths, data, options);
                } else {
                    runInterruptibly(cancel, [&]() { r = evaluateDesigns(grasp, paths, data, options); });
                }
            }
            if (!r.ok) {
                std::string path = leadingPath(r.error);
                for (const std::string& p : paths) {
                    if (r.error.find(p) != std::string::npos) {
                        path = p;
                        break;
                    }
                }
                raise("ParameterError", r.error, path);
            }
            py::dict d;
            const auto n = static_cast<py::ssize_t>(r.rows);
            for (const EvaluateOutput o : options.outputs) {
                const EvaluateResult::Rows& rows = r.output(o);
                const char* name = evaluateOutputName(o);
                if (o == EvaluateOutput::Verdict) {
                    py::array_t<std::int8_t> v(n);
                    std::copy(r.verdicts.begin(), r.verdicts.end(), v.mutable_data());
                    d[name] = v;
                } else if (o == EvaluateOutput::Valid || o == EvaluateOutput::InEquilibrium) {
                    py::array_t<bool> v(n);
                    for (py::ssize_t k = 0; k < n; ++k) {
                        v.mutable_at(k) = rows(k, 0) != 0.0;
                    }
                    d[name] = v;
                } else {
                    std::vector<py::ssize_t> shape{n};
                    if (rows.cols() == 3) {
                        shape.push_back(3);
                    } else if (rows.cols() == 9) {
                        shape.push_back(3);
                        shape.push_back(3);
                    }
                    py::array_t<double> v(shape);
                    std::copy(rows.data(), rows.data() + rows.size(), v.mutable_data());
                    d[name] = v;
                }
            }
            py::list errors;
            for (const EvaluateRowError& e : r.rowErrors) {
                errors.append(py::make_tuple(e.row, e.message));
            }
            d["errors"] = errors;
            return d;
        },
        py::arg("grasp"), py::arg("paths"), py::arg("values"), py::kw_only(),
        py::arg("outputs") = std::vector<std::string>{"eigenvalues", "verdict"}, py::arg("follow_outline") = false,
        py::arg("reclose") = false, py::arg("rebalance") = false, py::arg("threads") = 0, py::arg("invalid") = "raise",
        R"doc(Analyses many designs of one grasp in C++, on all cores, without the GIL.

`values` is an (N, P) array: row r sets the parameter at paths[k] to values[r, k] in a copy of
the grasp (then the steps: follow_outline, reclose, rebalance), which is analysed as analyze()
would (without sensitivities). Returns a dict of arrays, one entry per output asked for:
eigenvalues (N, 3), verdict (N,) int8 codes into prehensile.VERDICTS, in_equilibrium (N,) bool,
wrench (N, 3), stiffness (N, 3, 3), eigenvectors (N, 3, 3), digits (N,), min_normal_force (N,),
margin (N,), epsilon (N,), valid (N,) bool; plus errors: (row, why) of the designs without an
analysis (NaN outputs). A bad path, a non-finite value or (invalid="raise") a value the model
refuses raises ParameterError naming the row and the path; invalid="mark" makes such designs
degenerate instead.)doc");
}

} // namespace prehensile::python
