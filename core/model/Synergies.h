#pragma once

// Hand-level synergies (file key `synergies`, version 9), SynGrasp's model: the joint references
// follow q_ref = S z, each synergy coordinate z_k behind a spring k_zk. One home for the matrix's
// shape, its rules and their words.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace prehensile {

struct Grasp;
struct GraspProblem;

/// The synergies of a hand. The matrix S has one row per joint of the hand in file order (finger
/// by finger, joint by joint) and one column per synergy; empty: none (every finger independent).
struct Synergies {
    /// S, rows of numbers: joint j of the hand, synergy k (rad per unit of z_k for a revolute joint,
    /// m for a prismatic one).
    std::vector<std::vector<double>> matrix;
    /// k_z per synergy, Nm/rad (> 0); rigidSynergy for a position-controlled synergy ("rigid").
    std::vector<double> stiffness;

    bool any() const { return !matrix.empty(); }
    std::size_t count() const { return stiffness.size(); }

    friend bool operator==(const Synergies&, const Synergies&) = default;
};

/// The stiffness of a rigid synergy ("rigid" in the file): its coordinate z_k is held, a
/// constraint; its column of S then couples nothing (SynGrasp's K_z^-1 = 0).
inline constexpr double rigidSynergy = std::numeric_limits<double>::infinity();

inline bool isRigidSynergy(double stiffness)
{
    return stiffness == rigidSynergy;
}

/// Limits of the synergies the model and its file accept.
struct SynergyLimits {
    static constexpr int maxSynergies = 16;
};

/// The number of joints of the hand: the rows S must have.
int handJointCount(const Grasp& grasp);

/// The row of S of joint `joint` of finger `finger` (file order).
int handJointRow(const Grasp& grasp, int finger, int joint);

/// The problems of the grasp's synergies: S with one row per joint of the hand and the same
/// number (1 to maxSynergies) of finite entries in each, one k_z per column, each > 0 or rigid,
/// and S of full column rank. Empty without synergies or when they are fine.
std::vector<GraspProblem> validateSynergies(const Grasp& grasp);

/// Paths of the synergy keys: "synergies.matrix[j][k]" and "synergies.stiffness[k]".
std::string synergyMatrixPath(int row, int column);
std::string synergyStiffnessPath(int synergy);

} // namespace prehensile
