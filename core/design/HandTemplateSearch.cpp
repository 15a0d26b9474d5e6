// The search of buildHandFromTemplate: each placement is built, closed, balanced and analysed; the
// first stable, layout-valid grasp wins. When none is, the best tried says why.
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "design/HandTemplate.h"
#include "geometry/PlacedContacts.h"

#include <string>

namespace prehensile {

namespace {

struct Candidate {
    std::optional<Grasp> grasp;
    std::vector<std::string> closeProblems;
    Verdict verdict = Verdict::Degenerate;
    std::string verdictReason;
    int layoutErrors = 0;
    std::string firstLayoutError;
    bool stable = false;

    bool ok() const { return grasp && closeProblems.empty() && stable && layoutErrors == 0; }
    /// Lower is better: closed before balanced before stable, fewer layout errors.
    int rank() const
    {
        if (!grasp) {
            return 1000;
        }
        const int closing = closeProblems.empty() ? 0 : 100;
        const int verdictRank = stable ? 0 : (verdict == Verdict::Marginal ? 10 : 20);
        return closing + verdictRank + layoutErrors;
    }
};

Candidate tryPlacement(const HandTemplateSpec& spec, const TemplatePlacement& placement)
{
    Candidate c;
    CloseHandOptions options;
    options.squeeze = spec.squeeze;
    Grasp open = buildOpenHand(spec, placement);
    // The contacts closing makes take the material of the link surface they lie on.
    for (Finger& f : open.fingers) {
        for (Joint& j : f.joints) {
            j.link.surface.model = spec.contactModel;
            j.link.surface.friction = spec.friction;
        }
    }
    const CloseHandResult closed = closeHand(open, options);
    c.closeProblems = closed.problems;
    if (!closed.grasp) {
        return c;
    }
    Grasp g = *closed.grasp;
    for (const PlacedContact& pc : placedContacts(*closed.grasp)) {
        Contact* contact = contactAt(g, pc.ref);
        contact->model = spec.contactModel;
        contact->friction = spec.friction;
    }
    AnalysisOptions ao;
    ao.sensitivities = false;
    const Analysis a = analyze(g, ao);
    c.verdict = a.verdict;
    c.verdictReason = a.reason;
    c.stable = a.stable();
    const std::vector<LayoutFinding> findings = checkLayout(g);
    const LayoutSummary layout = summarizeLayout(findings);
    c.layoutErrors = layout.errors + (layout.incomplete ? 1 : 0);
    for (const LayoutFinding& f : findings) {
        if (f.severity == FindingSeverity::Error) {
            c.firstLayoutError = f.message;
            break;
        }
    }
    c.grasp = std::move(g);
    return c;
}

bool frictionless(const HandTemplateSpec& spec)
{
    return spec.contactModel == ContactModel::Sliding || !(spec.friction > 0.0);
}

std::string diagnosis(const HandTemplateSpec& spec, const Candidate& best, int tried)
{
    const std::string object = templateObjectName(spec.object.kind);
    if (spec.object.kind == TemplateObjectKind::Disc && spec.contactModel == ContactModel::Sliding) {
        return "a frictionless grasp of a disc cannot resist turning: every contact normal passes through the "
               "disc's centre, so no contact force has a moment about it and the disc is free to spin (a zero "
               "eigenvalue, marginal at best). Use rolling or sticking contacts with friction "
               "(--contact-model rolling --friction 0.5)";
    }
    std::string why =
        "none of the " + std::to_string(tried) + " placements tried gave a stable, layout-valid grasp of the " + object;
    if (!best.grasp) {
        return why + ": the hand could not close on it (" +
               (best.closeProblems.empty() ? std::string("no outline") : best.closeProblems.front()) +
               "); make the links longer or the palm narrower";
    }
    if (!best.closeProblems.empty()) {
        return why + "; the nearest: " + best.closeProblems.front() +
               ". Make the links longer, the palm narrower or the object larger";
    }
    if (!best.stable) {
        why += "; the nearest is " + std::string(verdictName(best.verdict)) + " (" + best.verdictReason + ")";
        if (best.verdict == Verdict::Marginal && frictionless(spec)) {
            return why + ". Use rolling or sticking contacts with friction, or more phalanges";
        }
        return why + ". Try a smaller squeeze, stiffer joints, or rolling or sticking contacts with friction";
    }
    return why + "; the nearest is stable but its layout is not: " + best.firstLayoutError +
           ". Try other link lengths or thicknesses, or another palm width";
}

} // namespace

HandTemplateResult buildHandFromTemplate(const HandTemplateSpec& spec)
{
    HandTemplateResult result;
    if (const std::vector<std::string> problems = validateHandTemplate(spec); !problems.empty()) {
        result.error = problems.front();
        return result;
    }
    std::optional<Candidate> best;
    for (const TemplatePlacement& placement : templatePlacements(spec)) {
        Candidate c = tryPlacement(spec, placement);
        ++result.tried;
        const bool done = c.ok();
        if (!best || c.rank() < best->rank()) {
            best = std::move(c);
        }
        if (done) {
            break;
        }
    }
    if (best && best->grasp) {
        result.grasp = best->grasp;
        result.verdict = best->verdict;
        result.stable = best->stable && best->closeProblems.empty();
        result.layoutValid = best->layoutErrors == 0;
    }
    if (!best || !best->ok()) {
        result.error = diagnosis(spec, best ? *best : Candidate{}, result.tried);
    }
    return result;
}

} // namespace prehensile
