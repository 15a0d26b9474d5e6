// prehensile._core: balancing the forces and closing the hand.
#include "Bindings.h"

namespace prehensile::python {

void bindBalance(py::module_& m)
{
    m.def(
        "balance",
        [](Grasp grasp, double minimumForce) {
            if (!(minimumForce > 0.0) || !std::isfinite(minimumForce)) {
                raise("ParameterError", "minimum_force: expected a number > 0 N, got " + formatNumber(minimumForce),
                      "minimum_force");
            }
            ForceBalance b;
            {
                py::gil_scoped_release release;
                b = balanceForces(grasp, BalanceOptions{minimumForce});
            }
            if (!b.balanced || !b.grasp) {
                raise("AnalysisError", "the forces do not balance: " + b.error, "");
            }
            return std::move(*b.grasp);
        },
        py::arg("grasp"), py::arg("minimum_force") = 0.1,
        "The grasp with its normal forces balanced (G^fs = 0, every force >= minimum_force, closest to the "
        "forces given); AnalysisError says why when no balance exists.");
    m.def(
        "close",
        [](Grasp grasp, double squeeze, bool keep) {
            if (!(squeeze >= 0.0) || !std::isfinite(squeeze)) {
                raise("ParameterError", "squeeze: expected a number >= 0 N, got " + formatNumber(squeeze), "squeeze");
            }
            CloseHandOptions options;
            options.squeeze = squeeze;
            CloseHandResult r;
            {
                py::gil_scoped_release release;
                r = keep ? keepFingersClosed(grasp, options) : closeHand(grasp, options);
            }
            if (!r.ok()) {
                const std::string why =
                    r.problems.empty() ? std::string("the object has no outline to close on") : r.problems.front();
                raise("AnalysisError", "the hand does not close: " + why, leadingPath(why));
            }
            return std::move(*r.grasp);
        },
        py::arg("grasp"), py::kw_only(), py::arg("squeeze") = 0.0, py::arg("keep") = false,
        "Closes the hand onto the object outline (keep=True: keeps an already closed hand on it after a change), "
        "places the contacts and balances the forces to `squeeze` N in all (0: the grasp's total).");
}

} // namespace prehensile::python
