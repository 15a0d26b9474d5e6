#pragma once

// The Python module's shared helpers: its errors (PathError, raised as prehensile.errors), numpy
// arrays, the dicts of sweeps and margins, and running work without the GIL. Included by the
// files of python/src/, one per area of the module (Bind*.cpp).

#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "design/Evaluate.h"
#include "design/ParameterSweep.h"
#include "design/StabilityMap.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "mechanics/Analysis.h"
#include "mechanics/ModeEnergyCurve.h"
#include "mechanics/ParameterPath.h"
#include "model/PaperExample.h"
#include "model/PartPath.h"
#include "model/Validation.h"
#include "quality/GraspHints.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;

namespace pybind11::detail {
/// A Boost.Container small_vector (Analysis::fingers) comes out as a Python list, as a std::vector
/// does (pybind11/stl.h's list caster).
template <class T, std::size_t N>
struct type_caster<boost::container::small_vector<T, N>> : list_caster<boost::container::small_vector<T, N>, T> {
};
} // namespace pybind11::detail

namespace prehensile::python {

/// An error the package raises as one of its own exceptions (prehensile/errors.py), with the
/// field path as an attribute.
struct PathError {
    const char* type; ///< "ProjectError", "ParameterError", "AnalysisError", "WriteError"
    std::string message;
    std::string path;
};

/// Throws the PathError the module raises as prehensile.errors.<type>(message, path).
[[noreturn]] void raise(const char* type, std::string message, std::string path = {});

/// A vector as a numpy array (a copy).
py::array_t<double> vectorArray(const Eigen::Ref<const Eigen::VectorXd>& v);

/// A sweep as the dict prehensile.sweep returns (docs/python.md).
py::dict sweepDict(const SweepResult& r);

/// One direction of a load margin as a dict: angle, margin, first_contact, slips.
py::dict marginDirection(const MarginDirection& m, const LoadMargin& margin);

/// The outputs named (prehensile.OUTPUTS); ParameterError for a name that is none.
std::vector<EvaluateOutput> outputsFrom(const std::vector<std::string>& names);

/// The path of a message that starts with one ("fingers[0].joints[1].stiffness: ..."), else "".
std::string leadingPath(const std::string& message);

/// A file's path as the C++ side takes it: ValueError when it holds a NUL character, as Python's
/// open() raises (the C library would take the name cut at the NUL, another file).
const std::string& filePath(const std::string& path, const char* function);

/// Whether analyze() keeps the GIL: a grasp of up to 8 contacts is analysed in microseconds (the
/// slowest measured, 8 contacts on one link, in 0.4 ms), in about the time that copying it and
/// handing the GIL over and back would add. A larger one is copied and analysed without the GIL.
bool analysedHoldingTheGil(const Grasp& grasp);

/// The value at a path of the grasp; ParameterError naming the path when there is none.
double parameterValue(Grasp& g, const std::string& path);

/// Runs `work` on a thread of its own while this one, which must not hold the GIL, looks for
/// Ctrl-C every 50 ms (taking the GIL to ask). A KeyboardInterrupt sets `cancel`, which `work`
/// reads to stop early, waits for it and is raised: nothing half-done is returned. An exception
/// of `work` is raised here.
template <class Work> void runInterruptibly(std::atomic<bool>& cancel, Work&& work)
{
    std::mutex mutex;
    std::condition_variable changed;
    bool finished = false;
    std::exception_ptr failure;
    std::thread worker([&]() {
        std::exception_ptr thrown;
        try {
            work();
        } catch (...) {
            thrown = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        failure = thrown;
        finished = true;
        changed.notify_one();
    });
    bool interrupted = false;
    std::unique_lock<std::mutex> lock(mutex);
    while (!changed.wait_for(lock, std::chrono::milliseconds(50), [&]() { return finished; })) {
        lock.unlock();
        if (!interrupted) {
            const py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {
                interrupted = true;
                cancel.store(true);
            }
        }
        lock.lock();
    }
    lock.unlock();
    worker.join();
    if (interrupted) {
        const py::gil_scoped_acquire acquire;
        throw py::error_already_set();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
}

/// The module's the Grasp class, loading, saving and the paper example.
void bindGrasp(py::module_& m);
/// The module's load, loads, paper_example and write_file.
void bindProjectFiles(py::module_& m);
/// The module's the analysis, its fingers and sensitivities, the hints and analyze().
void bindAnalysis(py::module_& m);
/// The module's analyze().
void bindAnalyze(py::module_& m);
/// The module's the layout checks, the grasp quality and the load margin.
void bindChecks(py::module_& m);
/// The module's balancing the forces and closing the hand.
void bindBalance(py::module_& m);
/// The module's sweeps, stability maps and mode energy curves.
void bindSweeps(py::module_& m);
/// The module's mode_energy().
void bindModeEnergy(py::module_& m);
/// The module's batch evaluation of many designs.
void bindEvaluate(py::module_& m);

} // namespace prehensile::python
