#include "io/SynergyJson.h"

#include "io/FieldError.h"
#include "io/JsonReader.h"
#include "model/Grasp.h"

namespace prehensile {

Synergies readSynergies(const Json& value)
{
    const ObjectReader object(value, "synergies", {"matrix", "stiffness"});
    Synergies s;
    const std::string matrixPath = object.pathOf("matrix");
    const std::size_t maxRows = static_cast<std::size_t>(GraspLimits::maxFingers) * GraspLimits::maxJoints;
    const Json& rows = readArray(object.required("matrix"), matrixPath, maxRows, "rows of synergies.matrix");
    s.matrix.resize(rows.size());
    for (std::size_t j = 0; j < rows.size(); ++j) {
        const std::string rowPath = elementPath(matrixPath, j);
        const Json& row = readArray(rows[j], rowPath, SynergyLimits::maxSynergies, "synergies");
        s.matrix[j].reserve(row.size());
        for (std::size_t k = 0; k < row.size(); ++k) {
            s.matrix[j].push_back(readNumber(row[k], elementPath(rowPath, k)));
        }
    }
    const std::string stiffnessPath = object.pathOf("stiffness");
    const Json& stiffness =
        readArray(object.required("stiffness"), stiffnessPath, SynergyLimits::maxSynergies, "synergy stiffnesses");
    s.stiffness.reserve(stiffness.size());
    for (std::size_t k = 0; k < stiffness.size(); ++k) {
        const Json& kz = stiffness[k];
        if (kz.is_string()) {
            if (kz.get_ref<const std::string&>() != "rigid") {
                throw FieldError(elementPath(stiffnessPath, k),
                                 "expected a number > 0 Nm/rad or \"rigid\", got " + describeJson(kz));
            }
            s.stiffness.push_back(rigidSynergy);
        } else {
            s.stiffness.push_back(readNumber(kz, elementPath(stiffnessPath, k)));
        }
    }
    return s;
}

Json synergiesJson(const Synergies& synergies)
{
    Json stiffness = Json::array();
    for (const double kz : synergies.stiffness) {
        if (isRigidSynergy(kz)) {
            stiffness.push_back("rigid");
        } else {
            stiffness.push_back(kz);
        }
    }
    return {{"matrix", synergies.matrix}, {"stiffness", stiffness}};
}

} // namespace prehensile
