// prehensile._core: the Grasp class, loading, saving, the paper example and write_file.
#include "Bindings.h"

namespace prehensile::python {

void bindGrasp(py::module_& m)
{
    // A Grasp may be shared between Python threads, and set() (with the GIL) replaces its parts.
    // So a function that releases the GIL takes the grasp by value: pybind11 copies it while the
    // GIL is held, and the work reads a grasp no other thread can change.
    py::class_<Grasp>(m, "Grasp", R"doc(A grasp project: the object, its outline and loads, and the fingers.

Load one with prehensile.load(path) or prehensile.loads(text); read and set any scalar
parameter by its path in the project file (docs/file-format.md), e.g.
grasp["fingers[0].joints[1].stiffness"] = 0.5.)doc")
        .def(py::init([]() { return Grasp{}; }), "An empty grasp (no fingers, no outline).")
        .def_readwrite("name", &Grasp::name)
        .def_readwrite("description", &Grasp::description)
        .def_property_readonly(
            "finger_count", [](const Grasp& g) { return g.fingers.size(); }, "How many fingers the grasp has.")
        .def(
            "copy", [](const Grasp& g) { return Grasp(g); }, "An independent copy of the grasp.")
        .def("__copy__", [](const Grasp& g) { return Grasp(g); })
        .def(
            "__deepcopy__", [](const Grasp& g, py::dict) { return Grasp(g); }, py::arg("memo"))
        .def("get", &parameterValue, py::arg("path"), "The value of the parameter at `path`, in SI units (see unit()).")
        .def("__getitem__", &parameterValue, py::arg("path"))
        .def(
            "unit",
            [](Grasp& g, const std::string& path) {
                const ParameterResolution r = resolveParameter(g, path);
                if (!r.ok()) {
                    raise("ParameterError", r.error, path);
                }
                return r.unit;
            },
            py::arg("path"), "The SI unit of the parameter at `path`: \"m\", \"rad\", \"1/m\", \"N/m\", ...")
        .def(
            "set",
            [](Grasp& g, const std::string& path, double value) {
                Grasp next = g;
                const ParameterResolution r = resolveParameter(next, path);
                if (!r.ok()) {
                    raise("ParameterError", r.error, path);
                }
                if (!std::isfinite(value)) {
                    raise("ParameterError", path + ": expected a finite number, got " + formatNumber(value), path);
                }
                r.ref.setByHand(value);
                std::vector<GraspProblem> problems = validateGrasp(next);
                if (r.outline) {
                    std::vector<GraspProblem> shape = validateObjectShape(next.objectShape);
                    problems.insert(problems.begin(), shape.begin(), shape.end());
                }
                for (const GraspProblem& p : problems) {
                    if (p.kind == ProblemKind::InvalidValue) {
                        raise("ParameterError", p.message, p.path);
                    }
                }
                // As a design point and a sweep do: kappa_o follows the outline when the outline
                // changes (evaluate's and sweep's followOutline), not when the object only moves.
                if (r.outline) {
                    deriveContactGeometry(next);
                }
                g = std::move(next);
            },
            py::arg("path"), py::arg("value"),
            R"doc(Sets the parameter at `path` to `value` (SI units).

A value the model refuses (a stiffness <= 0, kappa_o + kappa_f <= 0, a non-finite number)
raises ParameterError naming the path and the value, and leaves the grasp as it was. A kappa_o
set by hand stops following the outline, and a geometry or material value of a contact on a
link's profile pins it there; a value of the outline re-applies its curvatures to
the contacts that follow it.)doc")
        .def(
            "__setitem__",
            [](py::object self, const std::string& path, double value) { self.attr("set")(path, value); },
            py::arg("path"), py::arg("value"))
        .def(
            "parameters", [](const Grasp& g) { return designParameterPaths(g); },
            "The path of every scalar parameter a study or the optimiser can set, in the order of the file.")
        .def(
            "dumps", [](const Grasp& g) { return serializeProject(g); },
            "The project's canonical text (what save() writes).")
        .def(
            "save",
            [](Grasp g, const std::string& path) {
                const std::string& file = filePath(path, "save");
                SafeWriteResult r;
                {
                    py::gil_scoped_release release;
                    r = saveProjectFile(file, g);
                }
                if (!r.ok()) {
                    raise("WriteError", r.error, path);
                }
            },
            py::arg("path"),
            "Writes the project safely (a temporary file, synced and read back, renamed over the target); "
            "raises WriteError and leaves any existing file as it was when it cannot.")
        .def("__eq__", [](const Grasp& a, const Grasp& b) { return a == b; })
        .def("__repr__",
             [](const Grasp& g) {
                 return "<prehensile.Grasp '" + g.name + "': " + std::to_string(g.fingers.size()) + " finger" +
                        (g.fingers.size() == 1 ? "" : "s") + ">";
             })
        .def(py::pickle([](const Grasp& g) { return serializeProject(g); },
                        [](const std::string& text) {
                            LoadResult r = parseProject(text);
                            if (!r.ok()) {
                                raise("ProjectError", r.error.message, r.error.path);
                            }
                            return std::move(*r.grasp);
                        }));
}

/// The module's load, loads, paper_example and write_file.
void bindProjectFiles(py::module_& m)
{
    m.def(
        "load",
        [](const std::string& path) {
            const std::string& file = filePath(path, "load");
            LoadResult r;
            {
                py::gil_scoped_release release;
                r = loadProjectFile(file);
            }
            if (!r.ok()) {
                const bool namesFile = r.error.message.find(path) != std::string::npos;
                raise("ProjectError", namesFile ? r.error.message : path + ": " + r.error.message, r.error.path);
            }
            return std::move(*r.grasp);
        },
        py::arg("path"),
        R"doc(Loads a project file (.grasp.json).

Raises ProjectError when the file cannot be read or holds a value the model refuses; the
message names the file and the field, and the error's `path` attribute is the field's path
("fingers[1].joints[0].stiffness"), empty for problems of the whole file.)doc");
    m.def(
        "loads",
        [](const std::string& text) {
            LoadResult r = parseProject(text);
            if (!r.ok()) {
                raise("ProjectError", r.error.message, r.error.path);
            }
            return std::move(*r.grasp);
        },
        py::arg("text"), "Parses a project from its JSON text; ProjectError as load().");
    m.def("paper_example", &paperExample, "The paper's two-finger example (docs/analysis.md).");
    m.def(
        "write_file",
        [](const std::string& path, const py::bytes& data) {
            const std::string& file = filePath(path, "write_file");
            char* buffer = nullptr;
            Py_ssize_t length = 0;
            if (PyBytes_AsStringAndSize(data.ptr(), &buffer, &length) != 0) {
                throw py::error_already_set();
            }
            SafeWriteResult r;
            {
                // data holds a reference to the bytes, which cannot change: no need of the GIL
                py::gil_scoped_release release;
                r = writeFileSafely(file, std::string_view(buffer, static_cast<std::size_t>(length)));
            }
            if (!r.ok()) {
                raise("WriteError", r.error, path);
            }
        },
        py::arg("path"), py::arg("data"),
        R"doc(Writes `data` (bytes) to `path` as the project writes every file: to a temporary file in
the same folder, every write checked, synced, read back and compared byte for byte, then renamed
over `path`, and the folder synced. A new file gets the usual permissions (0666 less the umask);
an existing one keeps its own. Raises WriteError naming the file and the reason in words (a full
disk, a read-only folder, a file size limit) and leaves any existing file as it was.)doc");
}

} // namespace prehensile::python
