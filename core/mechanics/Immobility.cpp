// immobility(): a rigid grasp's motions classified by the order that holds them.

#include "mechanics/Analysis.h"
#include "mechanics/FirstOrderMotion.h"

#include <string>
#include <utility>

namespace prehensile {

Immobility immobility(const Analysis& a, const Grasp& grasp)
{
    Immobility out;
    for (const Finger& f : grasp.fingers) {
        for (const Contact& c : f.baseContacts) {
            out.rigid = out.rigid || c.anyRigid();
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                out.rigid = out.rigid || c.anyRigid();
            }
        }
    }
    if (!out.rigid || !a.valid()) {
        out.summary = std::string("not classified (the grasp is ") + verdictName(a.verdict) + ")";
        return out;
    }
    const double size = objectSize(grasp);
    const int allowed = 3 - a.immobilised;
    // The verdict's zero band (VerdictTolerances' default) on the finite eigenvalues.
    const double zero = VerdictTolerances{}.relativeEigenvalue *
                        (allowed > 0 ? a.eigenvalues.head(allowed).cwiseAbs().maxCoeff() : 0.0);
    for (int p = 0; p < 3; ++p) {
        ImmobilityMotion m;
        m.direction = a.eigenvectors.col(p);
        m.eigenvalue = a.eigenvalues(p);
        m.words = describeDisplacement(m.direction, size);
        m.behaviour = p >= allowed           ? "immobilised"
                      : m.eigenvalue > zero  ? "held"
                      : m.eigenvalue < -zero ? "escapes"
                                             : "undecided";
        (p < allowed ? out.secondOrder : out.firstOrder).push_back(std::move(m));
    }
    switch (a.verdict) {
    case Verdict::Stable:
        out.summary = a.immobilised == 3 ? "immobilised at first order" : "immobilised at second order";
        break;
    case Verdict::Unstable:
        out.summary = "escapes at second order";
        for (const FingerAnalysis& f : a.fingers) {
            if (f.internalNegativeModes > 0) {
                out.summary = "not classified (a finger is unstable by itself)";
            }
        }
        break;
    case Verdict::Marginal:
        out.summary = "undecided at second order";
        break;
    default:
        out.summary = std::string("not classified (the grasp is ") + verdictName(a.verdict) + ")";
        break;
    }
    return out;
}

} // namespace prehensile
