#include "script/EditScript.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>

namespace prehensile::widgets {

namespace {

using nlohmann::json;

struct ActionSpec {
    const char* name;
    ScriptAction action;
    std::set<std::string> keys; ///< allowed besides "do" and "comment"
};

const std::array<ActionSpec, 22>& actions()
{
    static const std::array<ActionSpec, 22> specs{{
        {"drag", ScriptAction::Drag, {"target", "by_mm", "to_mm", "moves", "shift"}},
        {"set", ScriptAction::Set, {"parameter", "value", "expect_refused"}},
        {"select", ScriptAction::Select, {"target"}},
        {"undo", ScriptAction::Undo, {"count"}},
        {"redo", ScriptAction::Redo, {"count"}},
        {"balance", ScriptAction::Balance, {"minimum_force"}},
        {"scale_squeeze", ScriptAction::ScaleSqueeze, {"factor"}},
        {"snap", ScriptAction::Snap, {"target"}},
        {"close", ScriptAction::Close, {"squeeze"}},
        {"keep_closed", ScriptAction::KeepClosed, {"on"}},
        {"new", ScriptAction::New, {}},
        {"new_hand",
         ScriptAction::NewHand,
         {"template", "fingers", "phalanges", "link_lengths", "thickness", "palm_width", "object", "contact_model",
          "friction", "squeeze"}},
        {"add_finger", ScriptAction::AddFinger, {"target"}},
        {"delete", ScriptAction::Delete, {"target"}},
        {"save", ScriptAction::Save, {"file"}},
        {"screenshot", ScriptAction::Screenshot, {"file"}},
        {"write_analysis", ScriptAction::WriteAnalysis, {"file"}},
        {"expect",
         ScriptAction::Expect,
         {"verdict", "eigenvalue", "min", "max", "parameter", "value", "tolerance", "no_check_errors", "max_residual",
          "modified", "grasp_valid", "banner", "force_closure", "epsilon", "margin", "map", "optimised",
          "optimise_feasible"}},
        {"wait", ScriptAction::Wait, {"seconds"}},
        {"autosave", ScriptAction::Autosave, {}},
        {"map", ScriptAction::Map, {"x", "y", "quantity", "follow_outline", "reclose", "rebalance", "file"}},
        {"optimise",
         ScriptAction::Optimise,
         {"parameters", "objective", "method", "min_force", "clean_layout", "evaluations", "apply", "follow_outline",
          "reclose", "rebalance", "file"}},
    }};
    return specs;
}

std::string shown(const json& v)
{
    std::string s = v.dump();
    if (s.size() > 60) {
        s = s.substr(0, 57) + "...";
    }
    return s;
}

[[noreturn]] void fail(const std::string& where, const std::string& what)
{
    throw std::runtime_error(where + ": " + what);
}

double number(const json& v, const std::string& where)
{
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
        fail(where, "expected a finite number, got " + shown(v));
    }
    return v.get<double>();
}

int count(const json& v, const std::string& where, int lo, int hi)
{
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
        fail(where,
             "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + shown(v));
    }
    return static_cast<int>(v.get<long long>());
}

std::string text(const json& v, const std::string& where)
{
    if (!v.is_string() || v.get<std::string>().empty()) {
        fail(where, "expected a non-empty string, got " + shown(v));
    }
    return v.get<std::string>();
}

bool flag(const json& v, const std::string& where)
{
    if (!v.is_boolean()) {
        fail(where, "expected true or false, got " + shown(v));
    }
    return v.get<bool>();
}

Eigen::Vector2d pair(const json& v, const std::string& where)
{
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
        !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>())) {
        fail(where, "expected [x, y] (two numbers, mm), got " + shown(v));
    }
    return {v[0].get<double>(), v[1].get<double>()};
}

/// [PATH, FROM, TO, STEPS] (steps: a map axis) or [PATH, LOWER, UPPER].
ScriptRange range(const json& v, const std::string& where, bool steps)
{
    const std::size_t size = steps ? 4 : 3;
    if (!v.is_array() || v.size() != size || !v[0].is_string() || !v[1].is_number() || !v[2].is_number() ||
        (steps && !v[3].is_number_integer())) {
        fail(where, std::string(steps ? "expected [PATH, FROM, TO, STEPS] (a path, two numbers, a whole number)"
                                      : "expected [PATH, LOWER, UPPER] (a path and two numbers)") +
                        ", got " + shown(v));
    }
    ScriptRange r;
    r.path = text(v[0], where + "[0]");
    r.from = number(v[1], where + "[1]");
    r.to = number(v[2], where + "[2]");
    if (steps) {
        r.steps = count(v[3], where + "[3]", 2, 1000);
    }
    return r;
}

std::string fileName(const json& v, const std::string& where)
{
    const std::string f = text(v, where);
    if (f.find("..") != std::string::npos || f.front() == '/') {
        fail(where, "expected a file name inside the output folder, got " + shown(v));
    }
    return f;
}

/// The fields of a new_hand step, as prehensile-cli new takes them (sizes in m).
HandTemplateSpec handSpec(const json& j, const std::string& where)
{
    HandTemplateSpec spec;
    auto field = [&where](const char* key) { return where + "." + key; };
    if (j.contains("template")) {
        const std::optional<HandTemplateKind> kind = handTemplateFromName(text(j.at("template"), field("template")));
        if (!kind) {
            fail(field("template"), "expected \"fingers\" or \"parallel-gripper\", got " + shown(j.at("template")));
        }
        spec.hand = *kind;
    }
    if (j.contains("fingers")) {
        spec.fingers = count(j.at("fingers"), field("fingers"), 2, maxTemplateFingers);
    }
    if (j.contains("phalanges")) {
        spec.phalanges = count(j.at("phalanges"), field("phalanges"), 1, 10);
    }
    if (j.contains("link_lengths")) {
        const json& v = j.at("link_lengths");
        if (!v.is_array() || v.empty()) {
            fail(field("link_lengths"), "expected an array of lengths in m, got " + shown(v));
        }
        for (std::size_t k = 0; k < v.size(); ++k) {
            spec.linkLengths.push_back(number(v[k], field("link_lengths") + "[" + std::to_string(k) + "]"));
        }
    }
    if (j.contains("thickness")) {
        spec.linkThickness = number(j.at("thickness"), field("thickness"));
    }
    if (j.contains("palm_width")) {
        spec.palmWidth = number(j.at("palm_width"), field("palm_width"));
    }
    if (!j.contains("object")) {
        fail(field("object"), "missing (the object: \"disc:R\", \"ellipse:A,B\", \"stadium:R,L\" or "
                              "\"rounded-square:S,R\", sizes in m)");
    }
    std::string error;
    const std::optional<TemplateObject> object = parseTemplateObject(text(j.at("object"), field("object")), error);
    if (!object) {
        fail(field("object"), error);
    }
    spec.object = *object;
    if (j.contains("contact_model")) {
        const std::string model = text(j.at("contact_model"), field("contact_model"));
        if (model == "rolling") {
            spec.contactModel = ContactModel::Rolling;
        } else if (model == "sticking") {
            spec.contactModel = ContactModel::Sticking;
        } else if (model != "sliding") {
            fail(field("contact_model"),
                 "expected \"sliding\", \"rolling\" or \"sticking\", got " + shown(j.at("contact_model")));
        }
    }
    if (j.contains("friction")) {
        spec.friction = number(j.at("friction"), field("friction"));
    }
    if (j.contains("squeeze")) {
        spec.squeeze = number(j.at("squeeze"), field("squeeze"));
    }
    if (const std::vector<std::string> problems = validateHandTemplate(spec); !problems.empty()) {
        fail(where, problems.front());
    }
    return spec;
}

/// The fields of one step: its JSON and where it is in the script ("steps[3]"), with readers
/// whose messages name the field.
struct StepFields {
    const json& j;
    const std::string& where;
    bool has(const char* key) const { return j.contains(key); }
    const json& at(const char* key) const { return j.at(key); }
    std::string field(const char* key) const { return where + "." + key; }
    void require(const char* key, const std::string& what) const
    {
        if (!has(key)) {
            fail(field(key), "missing (" + what + ")");
        }
    }
};

/// The steps a map or an optimiser applies at every point.
void readDesignSteps(const StepFields& f, ScriptStep& s)
{
    if (f.has("follow_outline")) {
        s.followOutline = flag(f.at("follow_outline"), f.field("follow_outline"));
    }
    if (f.has("reclose")) {
        s.reclose = flag(f.at("reclose"), f.field("reclose"));
    }
    if (f.has("rebalance")) {
        s.rebalance = flag(f.at("rebalance"), f.field("rebalance"));
    }
}

/// A drag: what it grabs, by how much or to where, in how many moves.
void parseDrag(const StepFields& f, ScriptStep& s)
{
    f.require("target", "what to grab, e.g. \"fingers[0].joints[1]\"");
    s.target = text(f.at("target"), f.field("target"));
    if (f.has("by_mm") == f.has("to_mm")) {
        fail(f.where, "a drag needs exactly one of by_mm (mouse travel) and to_mm (f.where the grabbed point goes)");
    }
    if (f.has("by_mm")) {
        s.byMm = pair(f.at("by_mm"), f.field("by_mm"));
    } else {
        s.toMm = pair(f.at("to_mm"), f.field("to_mm"));
    }
    if (f.has("moves")) {
        s.moves = count(f.at("moves"), f.field("moves"), 1, 1000);
    }
    if (f.has("shift")) {
        s.shift = flag(f.at("shift"), f.field("shift"));
    }
}

/// A set: the parameter and its value (a number, or a text such as a joint type).
void parseSet(const StepFields& f, ScriptStep& s)
{
    f.require("parameter", "a parameter path, e.g. \"fingers[0].joints[1].contacts[0].kappa_o\"");
    f.require("value", "the new value in SI units, as in the project file");
    s.parameter = text(f.at("parameter"), f.field("parameter"));
    if (f.at("value").is_string()) {
        s.text = text(f.at("value"), f.field("value"));
    } else {
        s.value = number(f.at("value"), f.field("value"));
    }
    if (f.has("expect_refused")) {
        s.expectRefused = flag(f.at("expect_refused"), f.field("expect_refused"));
    }
}

/// A map: its two parameters, the quantity, the file and the steps at every point.
void parseMap(const StepFields& f, ScriptStep& s)
{
    f.require("x", "[PATH, FROM, TO, STEPS]: the first parameter");
    f.require("y", "[PATH, FROM, TO, STEPS]: the second parameter");
    s.mapX = range(f.at("x"), f.field("x"), true);
    s.mapY = range(f.at("y"), f.field("y"), true);
    if (f.has("quantity")) {
        s.quantity = text(f.at("quantity"), f.field("quantity"));
        const std::set<std::string> known{"lambda_min", "lambda_2", "lambda_3", "margin", "epsilon", "valid"};
        if (known.count(s.quantity) == 0) {
            fail(f.field("quantity"), "unknown quantity \"" + s.quantity +
                                          "\" (allowed: lambda_min, lambda_2, lambda_3, margin, epsilon, valid)");
        }
    }
    if (f.has("file")) {
        s.file = fileName(f.at("file"), f.field("file"));
    }
    readDesignSteps(f, s);
}

/// An optimise: its parameters and bounds, objective, method, constraints and steps.
void parseOptimise(const StepFields& f, ScriptStep& s)
{
    f.require("parameters", "a list of [PATH, LOWER, UPPER]");
    const json& list = f.at("parameters");
    if (!list.is_array() || list.empty()) {
        fail(f.field("parameters"), "expected a non-empty list of [PATH, LOWER, UPPER], got " + shown(list));
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
        s.optimiseParameters.push_back(range(list[k], f.field("parameters") + "[" + std::to_string(k) + "]", false));
    }
    if (f.has("objective")) {
        s.objective = text(f.at("objective"), f.field("objective"));
        if (s.objective != "lambda_min" && s.objective != "margin" && s.objective != "epsilon") {
            fail(f.field("objective"),
                 "unknown objective \"" + s.objective + "\" (allowed: lambda_min, margin, epsilon)");
        }
    }
    if (f.has("method")) {
        s.method = text(f.at("method"), f.field("method"));
        if (s.method != "mma" && s.method != "slsqp" && s.method != "cobyla" && s.method != "multistart") {
            fail(f.field("method"), "unknown method \"" + s.method + "\" (allowed: mma, slsqp, cobyla, multistart)");
        }
    }
    if (f.has("min_force")) {
        s.minimumNormalForce = number(f.at("min_force"), f.field("min_force"));
        if (!(*s.minimumNormalForce > 0.0)) {
            fail(f.field("min_force"), "expected a force > 0 N, got " + shown(f.at("min_force")));
        }
    }
    if (f.has("clean_layout")) {
        s.cleanLayout = flag(f.at("clean_layout"), f.field("clean_layout"));
    }
    if (f.has("evaluations")) {
        s.evaluations = count(f.at("evaluations"), f.field("evaluations"), 1, 100000);
    }
    if (f.has("apply")) {
        s.apply = flag(f.at("apply"), f.field("apply"));
    }
    if (f.has("file")) {
        s.file = fileName(f.at("file"), f.field("file"));
    }
    readDesignSteps(f, s);
}

/// What an expect checks: the verdicts, and the one quantity it bounds (an eigenvalue, a
/// parameter, epsilon, a margin, the map or the optimised result).
void parseExpectTargets(const StepFields& f, ScriptStep& s)
{
    if (f.has("verdict")) {
        const json& v = f.at("verdict");
        const std::set<std::string> known{"stable", "marginal", "unstable", "not in equilibrium", "degenerate"};
        std::vector<std::string> words;
        if (v.is_string()) {
            words.push_back(v.get<std::string>());
        } else if (v.is_array() && !v.empty() &&
                   std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_string(); })) {
            for (const json& e : v) {
                words.push_back(e.get<std::string>());
            }
        } else {
            fail(f.field("verdict"), "expected a verdict or a list of verdicts, got " + shown(v));
        }
        for (const std::string& w : words) {
            if (known.count(w) == 0) {
                fail(f.field("verdict"),
                     "unknown verdict \"" + w +
                         "\" (allowed: stable, marginal, unstable, not in equilibrium, degenerate)");
            }
        }
        s.verdicts = words;
    }
    if (f.has("eigenvalue")) {
        s.eigenvalue = count(f.at("eigenvalue"), f.field("eigenvalue"), 0, 2);
    }
    if (f.has("parameter")) {
        s.parameter = text(f.at("parameter"), f.field("parameter"));
    }
    if (f.has("epsilon")) {
        s.epsilon = text(f.at("epsilon"), f.field("epsilon"));
        if (*s.epsilon != "l1" && *s.epsilon != "l_infinity") {
            fail(f.field("epsilon"), "expected \"l1\" or \"l_infinity\", got \"" + *s.epsilon + "\"");
        }
    }
    if (f.has("margin")) {
        s.margin = text(f.at("margin"), f.field("margin"));
        if (*s.margin != "weakest" && *s.margin != "counter_clockwise" && *s.margin != "clockwise") {
            fail(f.field("margin"),
                 "expected \"weakest\", \"counter_clockwise\" or \"clockwise\", got \"" + *s.margin + "\"");
        }
    }
    if (f.has("map")) {
        s.map = text(f.at("map"), f.field("map"));
        if (*s.map != "smallest" && *s.map != "largest" && *s.map != "positive_share" && *s.map != "contour_segments") {
            fail(f.field("map"), "expected \"smallest\", \"largest\", \"positive_share\" or "
                                 "\"contour_segments\", got \"" +
                                     *s.map + "\"");
        }
    }
    if (f.has("optimised")) {
        s.optimised = text(f.at("optimised"), f.field("optimised"));
        if (*s.optimised != "objective" && *s.optimised != "start_objective" && *s.optimised != "evaluations") {
            fail(f.field("optimised"),
                 "expected \"objective\", \"start_objective\" or \"evaluations\", got \"" + *s.optimised + "\"");
        }
    }
    if (f.has("optimise_feasible")) {
        s.optimiseFeasible = flag(f.at("optimise_feasible"), f.field("optimise_feasible"));
    }
}

/// An expect's bounds (min, max, value, tolerance) and its checks of the editor (force closure,
/// check errors, residual, modified, valid, banner); that it checks something.
void parseExpectBounds(const StepFields& f, ScriptStep& s)
{
    if ((s.eigenvalue ? 1 : 0) + (s.parameter.empty() ? 0 : 1) + (s.epsilon ? 1 : 0) + (s.margin ? 1 : 0) +
            (s.map ? 1 : 0) + (s.optimised ? 1 : 0) >
        1) {
        fail(f.where, "one expect bounds one of an eigenvalue, a parameter, epsilon, a margin, the map or the "
                      "optimised result");
    }
    if (f.has("min")) {
        s.minimum = number(f.at("min"), f.field("min"));
    }
    if (f.has("max")) {
        s.maximum = number(f.at("max"), f.field("max"));
    }
    if (f.has("value")) {
        s.value = number(f.at("value"), f.field("value"));
    }
    if (f.has("tolerance")) {
        s.tolerance = number(f.at("tolerance"), f.field("tolerance"));
    }
    const bool bounded = s.minimum || s.maximum || s.value;
    const bool ranged = s.eigenvalue || s.epsilon || s.margin || s.map || s.optimised;
    if (bounded && !ranged && s.parameter.empty()) {
        fail(f.where, "min, max and value bound an eigenvalue, a parameter, epsilon, a margin, the map or the "
                      "optimised result: name one");
    }
    if ((ranged || !s.parameter.empty()) && !bounded) {
        fail(f.where, "give min, max or value for the " + std::string(s.eigenvalue  ? "eigenvalue"
                                                                      : s.epsilon   ? "epsilon"
                                                                      : s.margin    ? "margin"
                                                                      : s.map       ? "map"
                                                                      : s.optimised ? "optimised result"
                                                                                    : "parameter"));
    }
    if (ranged && s.value) {
        fail(f.field("value"), std::string(s.eigenvalue ? "an eigenvalue"
                                           : s.epsilon  ? "epsilon"
                                           : s.margin   ? "a margin"
                                           : s.map      ? "the map"
                                                        : "the optimised result") +
                                   " is bounded with min and max");
    }
    if (f.has("force_closure")) {
        s.forceClosure = flag(f.at("force_closure"), f.field("force_closure"));
    }
    if (f.has("no_check_errors")) {
        s.noCheckErrors = flag(f.at("no_check_errors"), f.field("no_check_errors"));
    }
    if (f.has("max_residual")) {
        s.maxResidual = number(f.at("max_residual"), f.field("max_residual"));
    }
    if (f.has("modified")) {
        s.modified = flag(f.at("modified"), f.field("modified"));
    }
    if (f.has("grasp_valid")) {
        s.graspValid = flag(f.at("grasp_valid"), f.field("grasp_valid"));
    }
    if (f.has("banner")) {
        s.banner = text(f.at("banner"), f.field("banner"));
    }
    if (s.verdicts.empty() && !s.eigenvalue && s.parameter.empty() && !s.noCheckErrors && !s.maxResidual &&
        !s.modified && !s.graspValid && !s.banner && !s.forceClosure && !s.epsilon && !s.margin && !s.map &&
        !s.optimised && !s.optimiseFeasible) {
        fail(f.where, "an expect needs something to check: verdict, eigenvalue, parameter, no_check_errors, "
                      "max_residual, modified, grasp_valid, banner, force_closure, epsilon, margin, map, "
                      "optimised or optimise_feasible");
    }
}

ScriptStep parseStep(const json& j, const std::string& where)
{
    if (!j.is_object()) {
        fail(where, "expected an object such as {\"do\": \"undo\"}, got " + shown(j));
    }
    if (!j.contains("do")) {
        fail(where + ".do",
             "missing (what the step does: new, new_hand, drag, set, select, add_finger, delete, undo, redo, "
             "balance, close, keep_closed, scale_squeeze, "
             "snap, save, screenshot, write_analysis, expect, wait, autosave, map, optimise)");
    }
    const std::string name = text(j.at("do"), where + ".do");
    const auto spec =
        std::find_if(actions().begin(), actions().end(), [&name](const ActionSpec& a) { return name == a.name; });
    if (spec == actions().end()) {
        std::string allowed;
        for (const ActionSpec& a : actions()) {
            allowed += (allowed.empty() ? "" : ", ") + std::string(a.name);
        }
        fail(where + ".do", "unknown action \"" + name + "\" (allowed: " + allowed + ")");
    }
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (it.key() != "do" && it.key() != "comment" && spec->keys.count(it.key()) == 0) {
            std::string allowed;
            for (const std::string& k : spec->keys) {
                allowed += (allowed.empty() ? "" : ", ") + k;
            }
            fail(where + "." + it.key(), "not a field of \"" + name + "\" (allowed: " + allowed + ")");
        }
    }
    ScriptStep s;
    s.action = spec->action;
    s.where = where;
    s.name = name;
    const StepFields fields{j, where};
    const auto has = [&fields](const char* key) { return fields.has(key); };
    const auto at = [&fields](const char* key) -> const json& { return fields.at(key); };
    const auto field = [&fields](const char* key) { return fields.field(key); };
    const auto require = [&fields](const char* key, const std::string& what) { fields.require(key, what); };
    switch (s.action) {
    case ScriptAction::Drag:
        parseDrag(fields, s);
        break;
    case ScriptAction::Set:
        parseSet(fields, s);
        break;
    case ScriptAction::Select:
    case ScriptAction::Snap:
        require("target", "e.g. \"fingers[0].joints[1].contacts[0]\"");
        s.target = text(at("target"), field("target"));
        break;
    case ScriptAction::Undo:
    case ScriptAction::Redo:
        if (has("count")) {
            s.count = count(at("count"), field("count"), 1, 100000);
        }
        break;
    case ScriptAction::Balance:
        if (has("minimum_force")) {
            s.minimumForce = number(at("minimum_force"), field("minimum_force"));
            if (s.minimumForce < 0.0) {
                fail(field("minimum_force"), "expected a force >= 0 N, got " + shown(at("minimum_force")));
            }
        }
        break;
    case ScriptAction::Close:
        if (has("squeeze")) {
            s.squeeze = number(at("squeeze"), field("squeeze"));
            if (!(s.squeeze > 0.0)) {
                fail(field("squeeze"), "expected a total normal force > 0 N, got " + shown(at("squeeze")));
            }
        }
        break;
    case ScriptAction::New:
        break;
    case ScriptAction::NewHand:
        s.hand = handSpec(j, where);
        break;
    case ScriptAction::AddFinger:
    case ScriptAction::Delete:
        if (has("target")) {
            s.target = text(at("target"), field("target"));
        }
        break;
    case ScriptAction::KeepClosed:
        if (has("on")) {
            s.on = flag(at("on"), field("on"));
        }
        break;
    case ScriptAction::ScaleSqueeze:
        require("factor", "how much to scale the internal force by");
        s.factor = number(at("factor"), field("factor"));
        break;
    case ScriptAction::Save:
        if (has("file")) {
            s.file = fileName(at("file"), field("file"));
        }
        break;
    case ScriptAction::Screenshot:
    case ScriptAction::WriteAnalysis:
        require("file", "a file name in the output folder");
        s.file = fileName(at("file"), field("file"));
        break;
    case ScriptAction::Autosave:
        break;
    case ScriptAction::Wait:
        require("seconds", "how long to run the event loop");
        s.seconds = number(at("seconds"), field("seconds"));
        if (s.seconds < 0.0 || s.seconds > 3600.0) {
            fail(field("seconds"), "expected 0 to 3600 s, got " + shown(at("seconds")));
        }
        break;
    case ScriptAction::Map:
        parseMap(fields, s);
        break;
    case ScriptAction::Optimise:
        parseOptimise(fields, s);
        break;
    case ScriptAction::Expect:
        parseExpectTargets(fields, s);
        parseExpectBounds(fields, s);
        break;
    }
    return s;
}

} // namespace

EditScriptParse parseEditScript(const std::string& textIn)
{
    EditScriptParse out;
    if (textIn.size() > maxEditScriptBytes) {
        out.error = "the script is " + std::to_string(textIn.size()) + " bytes; at most " +
                    std::to_string(maxEditScriptBytes) + " are read";
        return out;
    }
    json doc;
    try {
        doc = json::parse(textIn);
    } catch (const json::exception& e) { // a syntax error, or a number beyond double range
        out.error = std::string("not JSON: ") + e.what();
        return out;
    }
    try {
        if (!doc.is_object()) {
            fail("script", "expected an object with \"steps\", got " + shown(doc));
        }
        for (auto it = doc.begin(); it != doc.end(); ++it) {
            const std::string& k = it.key();
            if (k != "format" && k != "version" && k != "description" && k != "project" && k != "steps" &&
                k != "comment") {
                fail(k, "not a field of a script (allowed: format, version, description, project, steps)");
            }
        }
        if (doc.contains("format") && doc.at("format") != "prehensile-script") {
            fail("format", "expected \"prehensile-script\", got " + shown(doc.at("format")));
        }
        if (doc.contains("version") && doc.at("version") != 1) {
            fail("version", "this build reads version 1, got " + shown(doc.at("version")));
        }
        EditScript script;
        if (doc.contains("description")) {
            script.description = text(doc.at("description"), "description");
        }
        if (doc.contains("project")) {
            script.project = text(doc.at("project"), "project");
        }
        if (!doc.contains("steps") || !doc.at("steps").is_array() || doc.at("steps").empty()) {
            fail("steps", "expected a non-empty list of steps");
        }
        const json& steps = doc.at("steps");
        if (steps.size() > 100000) {
            fail("steps", "at most 100000 steps, got " + std::to_string(steps.size()));
        }
        for (std::size_t i = 0; i < steps.size(); ++i) {
            script.steps.push_back(parseStep(steps[i], "steps[" + std::to_string(i) + "]"));
        }
        out.script = std::move(script);
    } catch (const std::runtime_error& e) {
        out.error = e.what();
    }
    return out;
}

} // namespace prehensile::widgets
