#include "script/ScriptExpectations.h"

#include "collision/LayoutFindingFormat.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "io/AnalysisJson.h"
#include "mechanics/ParameterPath.h"
#include "panels/AnalysisPanel.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"
#include "window/AnalysisViews.h"
#include "window/MainWindow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace prehensile::widgets {

std::string formatScriptNumber(double v)
{
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
}

/// object.outline.{radius, semi_axis_x, semi_axis_y, length, placement.x, placement.y,
/// placement.theta}: the entry of the shape, or null.
/// The value of a parameter of the grasp, or an error naming the path.
bool readParameter(const Grasp& g, const std::string& path, double* value, std::string* why)
{
    Grasp copy = g;
    const ParameterResolution r = resolveParameter(copy, path);
    if (!r.ok()) {
        *why = r.error;
        return false;
    }
    *value = r.ref.value();
    return true;
}

namespace {

/// Whether v lies within the step's bounds (value +- tolerance, min, max), and the line that
/// says so: "eigenvalue 0 >= 1 (3.2)" or "eigenvalue 0 >= 1, got 0.5".
std::pair<bool, std::string> bounds(const ScriptStep& s, double v, const std::string& what)
{
    std::string range;
    bool ok = true;
    if (s.value) {
        ok = std::abs(v - *s.value) <= s.tolerance;
        range = " = " + formatScriptNumber(*s.value) + " +- " + formatScriptNumber(s.tolerance);
    }
    if (s.minimum) {
        ok = ok && v >= *s.minimum;
        range += " >= " + formatScriptNumber(*s.minimum);
    }
    if (s.maximum) {
        ok = ok && v <= *s.maximum;
        range += " <= " + formatScriptNumber(*s.maximum);
    }
    return std::make_pair(ok, what + range + (ok ? " (" : ", got ") + formatScriptNumber(v) + (ok ? ")" : ""));
}

/// What an expect reads of a map: its smallest or largest value, the share of its points above
/// zero, or the number of segments of its zero contour.
double mapMeasure(const StabilityMap& m, const std::string& which)
{
    if (which == "contour_segments") {
        return static_cast<double>(zeroContour(m).size());
    }
    double smallest = std::numeric_limits<double>::infinity();
    double largest = -std::numeric_limits<double>::infinity();
    int positive = 0;
    int counted = 0;
    for (Eigen::Index k = 0; k < m.values.size(); ++k) {
        const double v = m.values.data()[k];
        if (std::isnan(v)) {
            continue;
        }
        ++counted;
        positive += v > 0.0 ? 1 : 0;
        smallest = std::min(smallest, v);
        largest = std::max(largest, v);
    }
    return which == "smallest"  ? smallest
           : which == "largest" ? largest
                                : (counted > 0 ? static_cast<double>(positive) / counted : 0.0);
}

/// The line of a no_check_errors expect (`wanted`: none expected) with the errors listed; sets ok.
std::string checkErrorsLine(LayoutChecker* checker, bool wanted, bool& ok)
{
    const int errors = checker->errorCount();
    ok = (errors == 0) == wanted;
    std::string line = wanted ? "no check errors" : "check errors";
    if (!ok || errors > 0) {
        std::vector<LayoutFinding> errorsOnly;
        for (const LayoutFinding& f : checker->findings()) {
            if (f.severity == FindingSeverity::Error) {
                errorsOnly.push_back(f);
            }
        }
        std::string text = layoutFindingsToText(errorsOnly);
        while (!text.empty() && text.back() == '\n') {
            text.pop_back();
        }
        std::string indented;
        for (char c : text) {
            indented += c;
            if (c == '\n') {
                indented += "      ";
            }
        }
        line += ", got " + std::to_string(errors) + (text.empty() ? "" : ":\n      " + indented);
    }
    return line;
}

} // namespace

ExpectationResult evaluateExpectations(const ScriptStep& s, MainWindow& window, const ScriptResults& results)
{
    ExpectationResult result;
    std::vector<std::string>& failed = result.failed;
    std::vector<std::string>& held = result.held;
    GraspDocument* doc = window.document();
    const Analysis& a = doc->analysis();
    const std::string verdict = verdictName(a.verdict);
    if (!s.verdicts.empty()) {
        std::string wanted;
        bool any = false;
        for (const std::string& v : s.verdicts) {
            wanted += (wanted.empty() ? "" : " or ") + v;
            any = any || v == verdict;
        }
        (any ? held : failed).push_back("verdict " + wanted + (any ? "" : ", got " + verdict + ": " + a.reason));
    }
    const auto bounds = [&s](double v, const std::string& what) { return prehensile::widgets::bounds(s, v, what); };
    if (s.eigenvalue) {
        const std::string what = "eigenvalue " + std::to_string(*s.eigenvalue);
        if (!a.valid()) {
            failed.push_back(what + ": the grasp is degenerate: " + a.reason);
        } else {
            const auto [ok, line] = bounds(a.eigenvalues(*s.eigenvalue), what);
            (ok ? held : failed).push_back(line);
        }
    }
    if (!s.parameter.empty()) {
        double v = 0.0;
        std::string why;
        if (!readParameter(doc->grasp(), s.parameter, &v, &why)) {
            result.error = why;
            return result;
        }
        const auto [ok, line] = bounds(v, s.parameter);
        (ok ? held : failed).push_back(line);
    }
    if (s.forceClosure || s.epsilon) {
        const GraspQuality q = graspQuality(doc->grasp());
        if (s.forceClosure) {
            const bool ok = q.forceClosure == *s.forceClosure;
            std::string line = *s.forceClosure ? "force closure" : "no force closure";
            if (!ok) {
                line += q.forceClosure ? ", got force closure" : ", got none: " + q.error;
            }
            (ok ? held : failed).push_back(line);
        }
        if (s.epsilon) {
            const bool l1 = *s.epsilon == "l1";
            const std::string what = "epsilon " + *s.epsilon;
            if (!l1 && !q.epsilonLInfinity) {
                failed.push_back(what + ": not computed (over " + std::to_string(maxLInfinityContacts) + " contacts)");
            } else {
                const auto [ok, line] = bounds(l1 ? q.epsilonL1 : *q.epsilonLInfinity, what);
                (ok ? held : failed).push_back(line);
            }
        }
    }
    if (s.margin) {
        const std::string what = "margin " + *s.margin;
        const LoadMargin m = loadMargin(doc->grasp(), a, 360);
        if (!m.ok) {
            failed.push_back(what + ": none: " + m.error);
        } else {
            const MarginDirection& d = *s.margin == "weakest"             ? m.weakest
                                       : *s.margin == "counter_clockwise" ? m.counterClockwise
                                                                          : m.clockwise;
            const auto [ok, line] = bounds(d.margin, what);
            (ok ? held : failed).push_back(line);
        }
    }
    if (s.map) {
        if (results.map == nullptr) {
            result.error = "map: no map step ran before this expect";
            return result;
        }
        const StabilityMap& m = *results.map;
        const auto [ok, line] = bounds(mapMeasure(m, *s.map), "map " + *s.map);
        (ok ? held : failed).push_back(line);
    }
    if (s.optimised || s.optimiseFeasible) {
        if (results.optimised == nullptr) {
            result.error = "optimised: no optimise step ran before this expect";
            return result;
        }
        const OptimiseResult& r = *results.optimised;
        if (s.optimiseFeasible) {
            const bool ok = r.feasible == *s.optimiseFeasible;
            (ok ? held : failed)
                .push_back(std::string(*s.optimiseFeasible ? "optimise feasible" : "optimise infeasible") +
                           (ok ? "" : ", got: " + r.message));
        }
        if (s.optimised) {
            const double value = *s.optimised == "objective"         ? r.best.objective
                                 : *s.optimised == "start_objective" ? r.start.objective
                                                                     : static_cast<double>(r.evaluations.size());
            const auto [ok, line] = bounds(value, "optimised " + *s.optimised);
            (ok ? held : failed).push_back(line);
        }
    }
    if (s.noCheckErrors) {
        bool ok = false;
        const std::string line = checkErrorsLine(window.analysisViews()->checker(), *s.noCheckErrors, ok);
        (ok ? held : failed).push_back(line);
    }
    if (s.graspValid || s.banner) {
        const LayoutSummary layout = summarizeLayout(window.analysisViews()->checker()->findings());
        if (s.graspValid) {
            const bool valid = graspValid(a.stable(), layout);
            const std::string line = std::string(*s.graspValid ? "grasp valid" : "grasp not valid") +
                                     " (stable: " + (a.stable() ? "yes" : "no") +
                                     ", layout: " + layoutSummaryText(layout) + ")";
            (valid == *s.graspValid ? held : failed).push_back(line);
        }
        if (s.banner) {
            const std::string shown = window.analysisPanel()->bannerText().toStdString();
            (shown == *s.banner ? held : failed)
                .push_back("banner \"" + *s.banner + "\"" + (shown == *s.banner ? "" : ", got \"" + shown + "\""));
        }
    }
    if (s.maxResidual) {
        const double force = a.wrench.head<2>().norm();
        const double moment = std::abs(a.wrench.z());
        const bool ok = a.valid() && force <= *s.maxResidual && moment <= *s.maxResidual;
        (ok ? held : failed)
            .push_back("residual |f| and |m| <= " + formatScriptNumber(*s.maxResidual) + (ok ? " (" : ", got ") +
                       formatScriptNumber(force) + " N, " + formatScriptNumber(moment) + " Nm" + (ok ? ")" : ""));
    }
    if (s.modified) {
        const bool ok = doc->isModified() == *s.modified;
        (ok ? held : failed)
            .push_back(std::string(*s.modified ? "modified" : "not modified") + (ok ? ""
                                                                                 : doc->isModified()
                                                                                     ? ", but it is"
                                                                                     : ", but it is not"));
    }
    return result;
}

} // namespace prehensile::widgets
