#include "model/JointCouplingSlice.h"

#include <algorithm>
#include <cstddef>

namespace prehensile {

void insertJointCoupling(Finger& finger, std::size_t index, const JointCouplingSlice& slice)
{
    std::vector<std::vector<double>>& k = finger.jointStiffness;
    if (!k.empty() || !slice.row.empty()) {
        const std::size_t n = k.size() + 1;
        std::vector<double> row = slice.row.size() == n ? slice.row : std::vector<double>(n, 0.0);
        for (std::size_t r = 0; r < k.size(); ++r) {
            const std::size_t other = r < index ? r : r + 1;
            k[r].insert(k[r].begin() + static_cast<std::ptrdiff_t>(std::min(index, k[r].size())), row[other]);
        }
        k.insert(k.begin() + static_cast<std::ptrdiff_t>(std::min(index, k.size())), row);
    }
    for (std::size_t t = 0; t < finger.tendons.size(); ++t) {
        std::vector<double>& radii = finger.tendons[t].radii;
        radii.insert(radii.begin() + static_cast<std::ptrdiff_t>(std::min(index, radii.size())),
                     t < slice.radii.size() ? slice.radii[t] : 0.0);
    }
}

JointCouplingSlice removeJointCoupling(Finger& finger, std::size_t index)
{
    JointCouplingSlice slice;
    std::vector<std::vector<double>>& k = finger.jointStiffness;
    if (index < k.size()) {
        slice.row = k[index];
        k.erase(k.begin() + static_cast<std::ptrdiff_t>(index));
        for (std::vector<double>& row : k) {
            if (index < row.size()) {
                row.erase(row.begin() + static_cast<std::ptrdiff_t>(index));
            }
        }
    }
    for (Tendon& t : finger.tendons) {
        slice.radii.push_back(index < t.radii.size() ? t.radii[index] : 0.0);
        if (index < t.radii.size()) {
            t.radii.erase(t.radii.begin() + static_cast<std::ptrdiff_t>(index));
        }
    }
    return slice;
}

} // namespace prehensile
