// The simulator agrees with the verdict (issue 35, docs/simulation.md): every shipped example is
// exported to MJCF, loaded by MuJoCo (from Debian) without a warning, let settle, pushed along
// each eigenvector of H^fs and integrated with the exported light damping. A grasp Prehensile
// calls stable comes back to its settled pose; an unstable one moves away into the directions its
// H^fs makes lose energy. The assertion covers the examples that are clearly one or the other
// (|lambda_1| > 1e-3 of the largest |lambda|, the turn measured at the object's rim so that every
// lambda is in N/m); every example is tabled on standard output (the table in
// docs/simulation.md is this output).

#include "export/MjcfExport.h"
#include "geometry/ObjectOutline.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "mechanics/Analysis.h"
#include "mechanics/Load.h"
#include "model/PartPath.h"

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace prehensile::test {
namespace {

std::vector<std::string> warnings;

void recordWarning(const char* message)
{
    warnings.emplace_back(message);
}

struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
};

/// The example's export loaded into MuJoCo.
struct Simulation {
    std::unique_ptr<mjModel, ModelDeleter> model;
    std::unique_ptr<mjData, DataDeleter> data;
    int objectDof = 0; ///< qvel index of object.x (object.y and object.theta follow)
    int objectQpos = 0;
};

Simulation load(const std::string& xml, const std::string& name)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "prehensile-mujoco-test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / (name + ".xml")).string();
    const SafeWriteResult written = writeFileSafely(path, xml);
    EXPECT_TRUE(written.ok()) << written.error;
    char error[1000] = "";
    Simulation s;
    s.model.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    EXPECT_TRUE(s.model) << name << ": " << error;
    EXPECT_STREQ(error, "") << name;
    if (!s.model) {
        return s;
    }
    s.data.reset(mj_makeData(s.model.get()));
    const int joint = mj_name2id(s.model.get(), mjOBJ_JOINT, "object.x");
    EXPECT_GE(joint, 0) << name;
    s.objectDof = s.model->jnt_dofadr[joint];
    s.objectQpos = s.model->jnt_qposadr[joint];
    return s;
}

Eigen::Vector3d objectPose(const Simulation& s)
{
    const double* q = s.data->qpos + s.objectQpos;
    return {q[0], q[1], q[2]};
}

void run(Simulation& s, double seconds)
{
    const int steps = static_cast<int>(std::lround(seconds / s.model->opt.timestep));
    for (int i = 0; i < steps; ++i) {
        mj_step(s.model.get(), s.data.get());
    }
}

/// Normal stiffness MuJoCo shows at each of its contacts: the normal force over the depth past
/// the margin, and the force; by pair (pad geom) name.
struct ContactReading {
    std::string pad;
    double stiffness = 0.0;
    double force = 0.0;
};

std::vector<ContactReading> readContacts(const Simulation& s)
{
    std::vector<ContactReading> out;
    for (int i = 0; i < s.data->ncon; ++i) {
        const mjContact& c = s.data->contact[i];
        mjtNum f[6];
        mj_contactForce(s.model.get(), s.data.get(), i, f);
        ContactReading r;
        // The pair's pad is whichever of its geoms is not the object's.
        const int body1 = s.model->geom_bodyid[c.geom1];
        const bool firstIsObject = std::string(mj_id2name(s.model.get(), mjOBJ_BODY, body1)) == "object";
        const char* pad = mj_id2name(s.model.get(), mjOBJ_GEOM, firstIsObject ? c.geom2 : c.geom1);
        r.pad = pad != nullptr ? pad : "";
        r.force = f[0];
        r.stiffness = f[0] / (c.includemargin - c.dist);
        out.push_back(r);
    }
    return out;
}

/// Size of a displacement from the settled pose: translation and the turn times the object's size.
double amplitude(const Eigen::Vector3d& d, double size)
{
    return std::hypot(d.x(), d.y(), d.z() * size);
}

struct PushResult {
    double peak = 0.0;    ///< largest amplitude in the first 20 ms (a quarter period of the examples' fastest modes), m
    double largest = 0.0; ///< over the whole run
    double final = 0.0;   ///< at the end
    Eigen::Vector3d escape = Eigen::Vector3d::Zero(); ///< object-frame displacement when it first passed 10 peaks
    bool returned() const { return final < 0.3 * peak && largest < 5.0 * peak; }
    bool escaped() const { return largest > 20.0 * peak; }
    /// Neither: it stays near where the push left it (friction holds it, or a neutral mode).
    bool stayed() const { return !returned() && !escaped(); }
};

PushResult push(Simulation& s, const Eigen::Vector3d& settledState, const Eigen::Vector3d& eps, double theta0,
                double size, double seconds)
{
    // The eigenvector is an object-frame displacement; the joints are base-frame x, y and theta.
    const Eigen::Vector2d v = Eigen::Rotation2Dd(theta0) * eps.head<2>();
    const double speed = 0.01; // m/s per unit of eps: an amplitude of some 10 um on the examples
    s.data->qvel[s.objectDof] += speed * v.x();
    s.data->qvel[s.objectDof + 1] += speed * v.y();
    s.data->qvel[s.objectDof + 2] += speed * eps.z();
    PushResult r;
    const double dt = s.model->opt.timestep;
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < steps; ++i) {
        mj_step(s.model.get(), s.data.get());
        const Eigen::Vector3d d = objectPose(s) - settledState;
        const double a = amplitude(d, size);
        if (i * dt < 0.02) {
            r.peak = std::max(r.peak, a);
        }
        if (r.escape.isZero() && r.peak > 0.0 && a > 10.0 * r.peak) {
            const Eigen::Vector2d local = Eigen::Rotation2Dd(-theta0) * d.head<2>();
            r.escape = Eigen::Vector3d(local.x(), local.y(), d.z());
        }
        r.largest = std::max(r.largest, a);
        r.final = a;
    }
    return r;
}

/// The eigenvalues of H^fs on the directions the rigid surfaces allow (all three without them),
/// with the turn measured as the arc length L zeta: the generalized problem
/// diag(lambda) x = mu (V^T D^2 V) x on the allowed eigenvectors V, D = diag(1, 1, L); ascending.
Eigen::VectorXd scaledEigenvalues(const Analysis& a, double length)
{
    const int allowed = 3 - a.immobilised;
    if (allowed <= 0) {
        return Eigen::VectorXd();
    }
    const Eigen::MatrixXd V = a.eigenvectors.leftCols(allowed);
    const Eigen::Vector3d d(1.0, 1.0, length);
    const Eigen::MatrixXd metric = V.transpose() * d.cwiseAbs2().asDiagonal() * V;
    const Eigen::MatrixXd h = a.eigenvalues.head(allowed).asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(h, metric);
    return solver.eigenvalues();
}

std::string number(const char* format, double v)
{
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

TEST(MujocoAgreement, EveryExampleLoadsSettlesAndAnswersThePushAsTheVerdictSays)
{
    mju_user_warning = recordWarning;
    const std::filesystem::path dir = std::filesystem::path(PREHENSILE_SOURCE_DIR) / "projects";
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().filename().string().ends_with(".grasp.json")) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 10u);
    std::printf("| example | verdict | lambda (N/m, Nm/rad) | lambda, turn scaled by L (N/m) | asserted | settled pose "
                "- drawn (um, um, mrad) | "
                "MuJoCo normal stiffness / S_p | settled force / analysed | push |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    int asserted = 0;
    for (const std::filesystem::path& file : files) {
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        LoadResult loaded = loadProjectFile(file.string());
        ASSERT_TRUE(loaded.ok()) << loaded.error.message;
        const Grasp& grasp = *loaded.grasp;
        const Analysis a = analyze(grasp, AnalysisOptions{.sensitivities = false});
        const MjcfModel exported = exportMjcf(grasp);
        warnings.clear();
        Simulation s = load(exported.xml, name);
        ASSERT_TRUE(s.model);
        EXPECT_TRUE(warnings.empty()) << warnings.front();
        // MuJoCo's inverse weights are the exporter's: its normal stiffness is then S_p's.
        mj_forward(s.model.get(), s.data.get());
        for (int w = 0; w < mjNWARNING; ++w) {
            EXPECT_EQ(s.data->warning[w].number, 0) << "MuJoCo warning " << w;
        }
        // Each joint's spring pushes with the analysed pre-torque at the drawn pose, eq. (27):
        // -stiffness (q0 - springref) = -tau_a, to rounding.
        for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
            for (std::size_t j = 0; j < grasp.fingers[i].joints.size(); ++j) {
                const int id =
                    mj_name2id(s.model.get(), mjOBJ_JOINT, jointPath(static_cast<int>(i), static_cast<int>(j)).c_str());
                ASSERT_GE(id, 0);
                const double tau = a.fingers[i].jointTorques(static_cast<Eigen::Index>(j));
                EXPECT_NEAR(s.data->qfrc_passive[s.model->jnt_dofadr[id]], -tau, 1e-12 * (1.0 + std::abs(tau)));
            }
        }
        // The exporter's inverse weights (linkInverseWeights, 2 / (3 m) for the object) are MuJoCo's
        // body_invweight0, to rounding: the contacts' normal stiffness rests on them.
        for (const MjcfContact& c : exported.contacts) {
            const int pad = mj_name2id(s.model.get(), mjOBJ_GEOM, c.padGeom.c_str());
            const int object = mj_name2id(s.model.get(), mjOBJ_GEOM, c.objectGeom.c_str());
            ASSERT_GE(pad, 0);
            ASSERT_GE(object, 0);
            const double mujoco = s.model->body_invweight0[2 * s.model->geom_bodyid[pad]] +
                                  s.model->body_invweight0[2 * s.model->geom_bodyid[object]];
            EXPECT_NEAR(c.inverseWeight, mujoco, 1e-9 * mujoco) << c.pair;
        }
        const Eigen::Vector3d drawn(grasp.objectPose.x, grasp.objectPose.y, grasp.objectPose.theta);
        run(s, 0.5);
        const Eigen::Vector3d settled = objectPose(s);
        const std::vector<ContactReading> contacts = readContacts(s);
        double worstStiffness = 1.0, worstForce = 1.0;
        for (const ContactReading& c : contacts) {
            const auto match = std::find_if(exported.contacts.begin(), exported.contacts.end(),
                                            [&](const MjcfContact& e) { return e.padGeom == c.pad; });
            ASSERT_NE(match, exported.contacts.end()) << c.pad;
            const double ks = c.stiffness / match->normalStiffness;
            const double fs = c.force / match->normalForce;
            worstStiffness = std::abs(ks - 1.0) > std::abs(worstStiffness - 1.0) ? ks : worstStiffness;
            worstForce = std::abs(fs - 1.0) > std::abs(worstForce - 1.0) ? fs : worstForce;
        }
        // Spheres, capsules and boxes collide in closed form: S_p and the analysed forces to 1e-4.
        // An ellipse or a tessellated outline goes through MuJoCo's convex solver, whose penetration
        // depth is an estimate (0.14 % and 0.8 % on the five-finger hand's ellipse): 1 % and 2 %.
        EXPECT_NEAR(worstStiffness, 1.0, 0.01);
        EXPECT_NEAR(worstForce, 1.0, 0.02);
        // The drawn pose is in equilibrium (G^fs = 0): MuJoCo settles there, to the convex solver's
        // estimate on the ellipse (5 um) and the friction's give under gravity (2 um).
        EXPECT_LT((settled - drawn).head<2>().norm(), 1e-5);
        EXPECT_LT(std::abs(settled.z() - drawn.z()), 1e-3);
        // The clear-verdict rule compares eigenvalues in one unit: the turn is scaled by the object's
        // size L (its bounding radius), so a turn zeta is the displacement L zeta of the object's rim
        // and every eigenvalue is in N/m (scaledEigenvalues). Congruence keeps the signs (Sylvester).
        const double size = std::max(ObjectOutline(grasp).boundingRadius(), 1e-3);
        const Eigen::VectorXd scaled = scaledEigenvalues(a, size);
        const bool clear = (a.verdict == Verdict::Stable || a.verdict == Verdict::Unstable) &&
                           std::abs(scaled(0)) > 1e-3 * scaled.cwiseAbs().maxCoeff();
        if (scaled.size() > 0 && std::isfinite(a.eigenvalues(0))) {
            EXPECT_EQ(scaled(0) < 0.0, a.eigenvalues(0) < 0.0);
        }
        asserted += clear ? 1 : 0;
        const bool friction = std::any_of(exported.contacts.begin(), exported.contacts.end(),
                                          [](const MjcfContact& c) { return c.condim > 1; });
        std::string pushes;
        const Eigen::Vector3d stateAfterSettle = settled;
        for (int k = 0; k < 3; ++k) {
            // Each push starts from the settled state, at rest.
            mj_resetData(s.model.get(), s.data.get());
            run(s, 0.5);
            const PushResult r = push(s, stateAfterSettle, a.eigenvectors.col(k), grasp.objectPose.theta, size, 2.0);
            const bool lossOfEnergy = r.escape.dot(a.stiffness * r.escape) < 0.0;
            pushes += (k > 0 ? ", " : "") + std::string(r.returned() ? "returns" : (r.escaped() ? "escapes" : "stays"));
            if (r.stayed()) {
                pushes +=
                    number(" (largest %.2g peaks, ", r.largest / r.peak) + number("ends at %.2g)", r.final / r.peak);
            }
            if (r.escaped() && !r.escape.isZero()) {
                pushes += number(" (e^T H e %.3g)", r.escape.dot(a.stiffness * r.escape) / r.escape.squaredNorm());
            }
            // Beyond the set (clear verdicts): every stable grasp of sliding contacts returns.
            if (!clear && !(a.verdict == Verdict::Stable && !friction)) {
                continue;
            }
            if (a.verdict == Verdict::Stable && !friction) {
                EXPECT_TRUE(r.returned())
                    << "push " << k << ": peak " << r.peak << " largest " << r.largest << " final " << r.final;
            } else if (a.verdict == Verdict::Stable) {
                // MuJoCo's friction has no tangential spring (S_p's y and zeta): it holds the object
                // near where the push left it (within 5 peaks: the friction's creep), and lets a
                // sticking contact roll (docs/simulation.md).
                EXPECT_FALSE(r.escaped()) << "push " << k << ": peak " << r.peak << " largest " << r.largest;
                EXPECT_LT(r.largest, 5.0 * r.peak) << "push " << k;
            } else if (k == 0) {
                EXPECT_TRUE(r.escaped()) << "push 0: peak " << r.peak << " largest " << r.largest;
                EXPECT_TRUE(lossOfEnergy) << "escaped along " << r.escape.transpose();
            }
        }
        std::string scaledText;
        for (Eigen::Index k = 0; k < scaled.size(); ++k) {
            scaledText += (k > 0 ? ", " : "") + number("%.4g", scaled(k));
        }
        std::printf("| %s | %s | %s, %s, %s | %s | %s | %s, %s, %s | %s | %s | %s |\n", name.c_str(),
                    verdictName(a.verdict), number("%.4g", a.eigenvalues(0)).c_str(),
                    number("%.4g", a.eigenvalues(1)).c_str(), number("%.4g", a.eigenvalues(2)).c_str(),
                    scaledText.c_str(), clear ? "yes" : "no", number("%.2f", 1e6 * (settled.x() - drawn.x())).c_str(),
                    number("%.2f", 1e6 * (settled.y() - drawn.y())).c_str(),
                    number("%.3f", 1e3 * (settled.z() - drawn.z())).c_str(), number("%.6f", worstStiffness).c_str(),
                    number("%.4f", worstForce).c_str(), pushes.c_str());
    }
    EXPECT_GE(asserted, 13);
}

} // namespace
} // namespace prehensile::test

namespace prehensile::test {
namespace {

// The loads as MuJoCo's actuator forces on the object's joints, against the core's load terms
// (Load.h: the wrench and d2V/deps2 at the drawn pose) on 20 seeded random centres of mass,
// external wrenches and object turns, and the moment at theta0 +- h against the exact dead-load
// moment (R(theta) c) x m g + M: the affine moment is exact at theta0, its slope is the exact
// derivative (to 1e-9 of m g |c|), and off theta0 it errs by at most m g |c| h^2 / 2 (second order).
TEST(MujocoAgreement, LoadsAreTheAnalysedWrenchAndItsStiffness)
{
    mju_user_warning = recordWarning;
    LoadResult loaded =
        loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example-under-gravity.grasp.json");
    ASSERT_TRUE(loaded.ok());
    std::srand(35);
    auto uniform = [](double lo, double hi) { return lo + (hi - lo) * (std::rand() / static_cast<double>(RAND_MAX)); };
    for (int trial = 0; trial < 20; ++trial) {
        Grasp g = *loaded.grasp;
        g.load.centreOfMass = Eigen::Vector2d(uniform(-0.01, 0.01), uniform(-0.01, 0.01));
        g.load.externalWrench = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-0.01, 0.01));
        g.load.gravity = Eigen::Vector2d(uniform(-10, 10), uniform(-10, 10));
        g.objectPose.theta = uniform(-1.0, 1.0);
        const LoadTerms terms = loadTerms(g);
        const MjcfModel exported = exportMjcf(g);
        Simulation s = load(exported.xml, "loads");
        ASSERT_TRUE(s.model);
        const int ax = mj_name2id(s.model.get(), mjOBJ_ACTUATOR, "object.load.x");
        const int ay = mj_name2id(s.model.get(), mjOBJ_ACTUATOR, "object.load.y");
        const int at = mj_name2id(s.model.get(), mjOBJ_ACTUATOR, "object.load.theta");
        ASSERT_TRUE(ax >= 0 && ay >= 0 && at >= 0);
        const double theta0 = g.objectPose.theta;
        auto forcesAt = [&](double theta) {
            s.data->qpos[s.objectQpos + 2] = theta;
            mj_forward(s.model.get(), s.data.get());
            return Eigen::Vector3d(s.data->actuator_force[ax], s.data->actuator_force[ay], s.data->actuator_force[at]);
        };
        const Eigen::Vector3d f0 = forcesAt(theta0);
        const Eigen::Vector2d baseForce = Eigen::Rotation2Dd(theta0) * terms.wrench.head<2>();
        const double scale = g.load.mass * g.load.gravity.norm() * (g.load.centreOfMass.norm() + 1e-3) + 1.0;
        EXPECT_NEAR(f0.x(), baseForce.x(), 1e-12 * scale);
        EXPECT_NEAR(f0.y(), baseForce.y(), 1e-12 * scale);
        EXPECT_NEAR(f0.z(), terms.wrench.z(), 1e-12 * scale);
        const double h = 1e-3;
        const Eigen::Vector2d weight = g.load.mass * g.load.gravity;
        auto exactMoment = [&](double theta) {
            const Eigen::Vector2d arm = Eigen::Rotation2Dd(theta) * g.load.centreOfMass;
            return arm.x() * weight.y() - arm.y() * weight.x() + g.load.externalWrench.z();
        };
        const double slope = (forcesAt(theta0 + h).z() - forcesAt(theta0 - h).z()) / (2.0 * h);
        // d2V/dzeta2 = -d(moment)/dtheta
        EXPECT_NEAR(slope, -terms.stiffness(2, 2), 1e-9 * scale);
        const double bound = 0.5 * weight.norm() * g.load.centreOfMass.norm() * h * h;
        EXPECT_LE(std::abs(forcesAt(theta0 + h).z() - exactMoment(theta0 + h)), bound * (1.0 + 1e-6) + 1e-15);
        EXPECT_NEAR(f0.z(), exactMoment(theta0), 1e-12 * scale);
    }
}

} // namespace
} // namespace prehensile::test

namespace prehensile::test {
namespace {

/// Area of the convex hull of points (Andrew's monotone chain).
double hullArea(std::vector<Eigen::Vector2d> p)
{
    std::sort(p.begin(), p.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) {
            --k;
        }
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) {
            --k;
        }
        h[k++] = p[i];
    }
    h.resize(k - 1);
    double a = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        const Eigen::Vector2d& u = h[i];
        const Eigen::Vector2d& v = h[(i + 1) % h.size()];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return 0.5 * a;
}

// An outline MuJoCo has no primitive for, and not convex (a chevron with filleted corners): its
// convex pieces reach MuJoCo as meshes whose areas add up to the outline's, so they cover it
// without overlap, and every contact is paired with one of them.
TEST(MujocoAgreement, ANonConvexOutlineIsItsConvexPiecesInMujoco)
{
    mju_user_warning = recordWarning;
    LoadResult loaded = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/parallel-gripper.grasp.json");
    ASSERT_TRUE(loaded.ok());
    Grasp g = *loaded.grasp;
    g.objectShape.kind = OutlineKind::RoundedPolygon;
    g.objectShape.radius = 0.002;
    g.objectShape.vertices = {{0.02, -0.01}, {0.02, 0.01}, {0.0, 0.0}, {-0.02, 0.01}, {-0.02, -0.01}, {0.0, -0.02}};
    const ObjectOutline outline(g);
    ASSERT_FALSE(outline.convex());
    double area = 0.0;
    const std::vector<Eigen::Vector2d> polygon = outline.tessellate(MjcfOptions{}.chordTolerance);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector2d& u = polygon[i];
        const Eigen::Vector2d& v = polygon[(i + 1) % polygon.size()];
        area += 0.5 * (u.x() * v.y() - v.x() * u.y());
    }
    const MjcfModel exported = exportMjcf(g);
    warnings.clear();
    Simulation s = load(exported.xml, "non-convex");
    ASSERT_TRUE(s.model);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    const int object = mj_name2id(s.model.get(), mjOBJ_BODY, "object");
    double pieces = 0.0;
    int meshes = 0;
    for (int geom = 0; geom < s.model->ngeom; ++geom) {
        if (s.model->geom_bodyid[geom] != object) {
            continue;
        }
        ASSERT_EQ(s.model->geom_type[geom], mjGEOM_MESH);
        const int mesh = s.model->geom_dataid[geom];
        // MuJoCo keeps a mesh in its own frame: turned and shifted, but areas are kept; the upper
        // face (half the vertices) is the piece.
        const float* v = s.model->mesh_vert + 3 * s.model->mesh_vertadr[mesh];
        std::vector<Eigen::Vector3d> points;
        for (int k = 0; k < s.model->mesh_vertnum[mesh]; ++k) {
            points.emplace_back(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
        }
        // The mesh frame's axes are its principal axes: the extrusion is the one along which the
        // points take two values only; project on the other two.
        int axis = 0;
        for (int a = 0; a < 3; ++a) {
            double lo = 1e9, hi = -1e9;
            for (const auto& p : points) {
                lo = std::min(lo, p(a));
                hi = std::max(hi, p(a));
            }
            const bool two = std::all_of(points.begin(), points.end(), [&](const auto& p) {
                return std::min(p(a) - lo, hi - p(a)) < 1e-6 * (hi - lo);
            });
            if (two) {
                axis = a;
            }
        }
        std::vector<Eigen::Vector2d> face;
        for (const auto& p : points) {
            face.emplace_back(p((axis + 1) % 3), p((axis + 2) % 3));
        }
        pieces += hullArea(face);
        ++meshes;
    }
    EXPECT_GT(meshes, 1);
    // Vertices are stored as float by MuJoCo: areas to 1e-5.
    EXPECT_NEAR(pieces, area, 1e-5 * area);
    for (const MjcfContact& c : exported.contacts) {
        EXPECT_EQ(c.objectGeom.rfind("object.pieces[", 0), 0u) << c.pair;
    }
}

} // namespace
} // namespace prehensile::test
