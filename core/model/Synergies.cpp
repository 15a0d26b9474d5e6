#include "model/Synergies.h"

#include "model/Grasp.h"
#include "model/PartPath.h"
#include "model/Validation.h"

#include <Eigen/SVD>
#include <cmath>

namespace prehensile {

namespace {

/// A column of S counts as dependent on the others when its singular value is below this fraction
/// of the largest: the rounding of entries typed in double is ~1e-16.
constexpr double rankTolerance = 1e-10;

void add(std::vector<GraspProblem>& out, const std::string& path, std::string message)
{
    out.push_back({ProblemKind::InvalidValue, path, path + ": " + std::move(message)});
}

/// The problems of S's shape and entries; false when there are any.
bool checkMatrix(const Grasp& grasp, std::vector<GraspProblem>& out)
{
    const auto& rows = grasp.synergies.matrix;
    const std::size_t joints = static_cast<std::size_t>(handJointCount(grasp));
    if (rows.size() != joints) {
        add(out, "synergies.matrix",
            "expected " + std::to_string(joints) + " rows (one per joint of the hand, finger by finger), got " +
                std::to_string(rows.size()));
        return false;
    }
    const std::size_t columns = rows.front().size();
    if (columns == 0 || columns > static_cast<std::size_t>(SynergyLimits::maxSynergies)) {
        add(out, "synergies.matrix[0]",
            "expected 1 to " + std::to_string(SynergyLimits::maxSynergies) + " numbers (one per synergy), got " +
                std::to_string(columns));
        return false;
    }
    for (std::size_t j = 0; j < rows.size(); ++j) {
        if (rows[j].size() != columns) {
            add(out, "synergies.matrix[" + std::to_string(j) + "]",
                "expected " + std::to_string(columns) + " numbers (one per synergy, as in row 0), got " +
                    std::to_string(rows[j].size()));
            return false;
        }
        for (std::size_t k = 0; k < columns; ++k) {
            if (!std::isfinite(rows[j][k])) {
                add(out, synergyMatrixPath(static_cast<int>(j), static_cast<int>(k)),
                    "expected a finite number, got " + formatNumber(rows[j][k]));
                return false;
            }
        }
    }
    return true;
}

} // namespace

int handJointCount(const Grasp& grasp)
{
    int n = 0;
    for (const Finger& f : grasp.fingers) {
        n += static_cast<int>(f.joints.size());
    }
    return n;
}

int handJointRow(const Grasp& grasp, int finger, int joint)
{
    int row = 0;
    for (int i = 0; i < finger; ++i) {
        row += static_cast<int>(grasp.fingers[static_cast<std::size_t>(i)].joints.size());
    }
    return row + joint;
}

std::string synergyMatrixPath(int row, int column)
{
    return "synergies.matrix[" + std::to_string(row) + "][" + std::to_string(column) + "]";
}

std::string synergyStiffnessPath(int synergy)
{
    return "synergies.stiffness[" + std::to_string(synergy) + "]";
}

std::vector<GraspProblem> validateSynergies(const Grasp& grasp)
{
    std::vector<GraspProblem> out;
    const Synergies& s = grasp.synergies;
    if (!s.any() && s.stiffness.empty()) {
        return out;
    }
    if (!s.any()) {
        add(out, "synergies.matrix", "expected one row per joint of the hand, got none");
        return out;
    }
    if (!checkMatrix(grasp, out)) {
        return out;
    }
    const std::size_t columns = s.matrix.front().size();
    if (s.stiffness.size() != columns) {
        add(out, "synergies.stiffness",
            "expected " + std::to_string(columns) + " stiffnesses (one per column of synergies.matrix), got " +
                std::to_string(s.stiffness.size()));
        return out;
    }
    for (std::size_t k = 0; k < columns; ++k) {
        const double kz = s.stiffness[k];
        // zero is refused too: a synergy behind no spring is free, and no preload holds it
        if (!isRigidSynergy(kz) && !(kz > 0.0 && std::isfinite(kz))) {
            add(out, synergyStiffnessPath(static_cast<int>(k)),
                "expected a number > 0 Nm/rad or \"rigid\", got " + formatNumber(kz));
            return out;
        }
    }
    Eigen::MatrixXd m(static_cast<Eigen::Index>(s.matrix.size()), static_cast<Eigen::Index>(columns));
    for (std::size_t j = 0; j < s.matrix.size(); ++j) {
        for (std::size_t k = 0; k < columns; ++k) {
            m(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = s.matrix[j][k];
        }
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    const Eigen::VectorXd& sigma = svd.singularValues();
    const Eigen::Index rank = (sigma.array() > rankTolerance * sigma(0)).count();
    if (sigma.size() < static_cast<Eigen::Index>(columns) || rank < static_cast<Eigen::Index>(columns)) {
        add(out, "synergies.matrix",
            "the synergies must be independent (S of full column rank): " + std::to_string(columns) +
                " columns but rank " + std::to_string(sigma.size() < 1 ? 0 : rank) + " (" +
                std::to_string(s.matrix.size()) + " joints)");
    }
    return out;
}

} // namespace prehensile
