// The brute-force grid the grasp planner answers to (tests/core/GraspPlannerTest.cpp): every pose
// of a grid over the planner's box, each closed, balanced and analysed exactly as a planner
// candidate (evaluatePlanCandidate), on the worker threads. Writes the grid's best and a sample
// of its points to a JSON file that the test reads and partly recomputes.
//
//   build/release/tests/tools/prehensile-planner-grid projects/paper-example.grasp.json
//       tests/data/planner/paper-example-grid.json [NX NY NTHETA]
//
// The box and the squeeze are those of tests/tools/PlannerGridBox.h (one home for both).
#include "PlannerGridBox.h"

#include "design/GraspPlanner.h"
#include "design/WorkerThreads.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

using namespace prehensile;

int main(int argc, char** argv)
{
    if (argc != 3 && argc != 6) {
        std::cerr << "usage: prehensile-planner-grid PROJECT OUT.json [NX NY NTHETA]\n";
        return 2;
    }
    const LoadResult loaded = loadProjectFile(argv[1]);
    if (!loaded.ok()) {
        std::cerr << loaded.error.message << "\n";
        return 2;
    }
    const Grasp& grasp = *loaded.grasp;
    const planner_grid::Box box;
    const int nx = argc == 6 ? std::stoi(argv[3]) : box.nx;
    const int ny = argc == 6 ? std::stoi(argv[4]) : box.ny;
    const int nt = argc == 6 ? std::stoi(argv[5]) : box.ntheta;
    PlanOptions po;
    const double rho = planCharacteristicLength(grasp, po);
    const std::size_t total = static_cast<std::size_t>(nx) * ny * nt;
    std::vector<PlanCandidate> points(total);
    std::atomic<std::size_t> next{0};
    const auto started = std::chrono::steady_clock::now();
    runOnThreads(0, total, [&]() {
        for (std::size_t i = next.fetch_add(1); i < total; i = next.fetch_add(1)) {
            const int ix = static_cast<int>(i / (static_cast<std::size_t>(ny) * nt));
            const int iy = static_cast<int>(i / nt % ny);
            const int it = static_cast<int>(i % nt);
            points[i] = evaluatePlanCandidate(grasp, box.pose(grasp.objectPose, ix, iy, it, nx, ny, nt), box.squeeze,
                                              DesignObjective::LambdaMin, rho);
            points[i].index = static_cast<int>(i);
        }
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::size_t best = 0;
    std::size_t feasible = 0;
    std::size_t stable = 0;
    for (std::size_t i = 0; i < total; ++i) {
        feasible += points[i].feasible ? 1 : 0;
        stable += points[i].feasible && points[i].stable ? 1 : 0;
        if (betterCandidate(points[i], points[best])) {
            best = i;
        }
    }
    const auto row = [&](std::size_t i) {
        const PlanCandidate& c = points[i];
        nlohmann::ordered_json j;
        j["x"] = c.pose.x;
        j["y"] = c.pose.y;
        j["theta"] = c.pose.theta;
        j["feasible"] = c.feasible;
        j["stable"] = c.stable;
        j["lambda_min"] = std::isfinite(c.lambdaMin) ? nlohmann::ordered_json(c.lambdaMin) : nlohmann::ordered_json();
        j["violation"] = c.violation;
        return j;
    };
    nlohmann::ordered_json out;
    out["project"] = "projects/paper-example.grasp.json";
    out["regenerate"] = "build/release/tests/tools/prehensile-planner-grid projects/paper-example.grasp.json "
                        "tests/data/planner/paper-example-grid.json";
    out["grid"] = {nx, ny, nt};
    out["squeeze"] = box.squeeze;
    out["characteristic_length"] = rho;
    out["points"] = total;
    out["feasible"] = feasible;
    out["stable_valid"] = stable;
    out["seconds"] = seconds;
    out["best"] = row(best);
    // A sample to recompute: the best, then every 997th point (a prime step, so every axis is
    // visited), feasible or not.
    nlohmann::ordered_json sample = nlohmann::ordered_json::array();
    sample.push_back(row(best));
    for (std::size_t i = 0; i < total; i += total < 5000 ? 1 : 997) {
        sample.push_back(row(i));
    }
    out["sample"] = sample;
    const std::string text = out.dump(1) + "\n";
    if (const SafeWriteResult w = writeFileSafely(argv[2], text); !w.ok()) {
        std::cerr << w.error << "\n";
        return 3;
    }
    std::printf("%zu points in %.1f s (%.3f ms each on the threads), %zu feasible, %zu stable and valid; best "
                "lambda_min %.9g N/m at (%.6f mm, %.6f mm, %.3f deg)\n",
                total, seconds, 1e3 * seconds / static_cast<double>(total), feasible, stable, points[best].lambdaMin,
                points[best].pose.x * 1e3, points[best].pose.y * 1e3,
                points[best].pose.theta * 180.0 / 3.141592653589793);
    return 0;
}
