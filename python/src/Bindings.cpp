#include "Bindings.h"

namespace prehensile::python {

[[noreturn]] void raise(const char* type, std::string message, std::string path)
{
    throw PathError{type, std::move(message), std::move(path)};
}

py::array_t<double> vectorArray(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    py::array_t<double> out(v.size());
    std::copy(v.data(), v.data() + v.size(), out.mutable_data());
    return out;
}

py::dict sweepDict(const SweepResult& r)
{
    const std::size_t n = r.points.size();
    py::array_t<double> value(n);
    py::array_t<double> eigenvalues({n, std::size_t{3}});
    py::array_t<double> wrench({n, std::size_t{3}});
    py::array_t<std::int8_t> verdict(n);
    for (std::size_t k = 0; k < n; ++k) {
        const SweepPoint& p = r.points[k];
        value.mutable_at(k) = p.value;
        verdict.mutable_at(k) = static_cast<std::int8_t>(p.verdict);
        for (int c = 0; c < 3; ++c) {
            eigenvalues.mutable_at(k, c) = p.valid ? p.eigenvalues(c) : std::nan("");
            wrench.mutable_at(k, c) = p.valid ? p.wrench(c) : std::nan("");
        }
    }
    py::list crossings;
    for (const ZeroCrossing& z : r.zeroCrossings) {
        py::dict d;
        d["value"] = z.value;
        d["stability_lost"] = z.stabilityLost;
        crossings.append(d);
    }
    py::dict d;
    d["path"] = r.path;
    d["unit"] = r.unit;
    d["current"] = r.currentValue;
    d["value"] = value;
    d["eigenvalues"] = eigenvalues;
    d["wrench"] = wrench;
    d["verdict"] = verdict;
    d["zero_crossings"] = crossings;
    return d;
}

py::dict marginDirection(const MarginDirection& m, const LoadMargin& margin)
{
    py::dict d;
    d["angle"] = m.angle;
    d["margin"] = m.margin;
    d["first_contact"] =
        m.firstContact >= 0
            ? py::object(py::str(contactPath(margin.contacts[static_cast<std::size_t>(m.firstContact)].finger,
                                             margin.contacts[static_cast<std::size_t>(m.firstContact)].joint,
                                             margin.contacts[static_cast<std::size_t>(m.firstContact)].contact)))
            : py::object(py::none());
    d["slips"] = m.slips;
    return d;
}

std::vector<EvaluateOutput> outputsFrom(const std::vector<std::string>& names)
{
    std::vector<EvaluateOutput> outputs;
    for (const std::string& name : names) {
        const std::optional<EvaluateOutput> o = evaluateOutputFromName(name);
        if (!o) {
            raise("ParameterError", "outputs: unknown output \"" + name + "\" (allowed: " + evaluateOutputNames() + ")",
                  "outputs");
        }
        outputs.push_back(*o);
    }
    if (outputs.empty()) {
        raise("ParameterError", "outputs: expected at least one output (allowed: " + evaluateOutputNames() + ")",
              "outputs");
    }
    return outputs;
}

std::string leadingPath(const std::string& message)
{
    const std::size_t colon = message.find(": ");
    if (colon == std::string::npos || message.find(' ') < colon) {
        return {};
    }
    return message.substr(0, colon);
}

const std::string& filePath(const std::string& path, const char* function)
{
    const std::size_t nul = path.find('\0');
    if (nul != std::string::npos) {
        std::string shown;
        for (const char c : path) {
            shown += c == '\0' ? std::string("\\0") : std::string(1, c);
        }
        throw py::value_error(std::string(function) + ": the path \"" + shown + "\" holds a NUL character (at " +
                              std::to_string(nul) + "), which no file name can");
    }
    return path;
}

bool analysedHoldingTheGil(const Grasp& grasp)
{
    std::size_t contacts = 0;
    for (const Finger& f : grasp.fingers) {
        contacts += f.baseContacts.size();
        for (const Joint& j : f.joints) {
            contacts += j.link.contacts.size();
        }
    }
    return contacts <= 8;
}

double parameterValue(Grasp& g, const std::string& path)
{
    const ParameterResolution r = resolveParameter(g, path);
    if (!r.ok()) {
        raise("ParameterError", r.error, path);
    }
    return r.ref.value();
}

} // namespace prehensile::python
