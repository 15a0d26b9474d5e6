#pragma once

#include "geometry/ContactGeometry.h"
#include "model/Grasp.h"

#include <string>
#include <string_view>

namespace prehensile {

/// A scalar parameter of a grasp, addressed by its path in the project file (docs/cli.md):
///   object.pose.{x, y, theta}
///   object.outline.{radius, semi_axis_x, semi_axis_y, length, placement.{x, y, theta}}
///   object.mass, object.centre_of_mass.{x, y}, object.external_wrench.{x, y, moment}, gravity.{x, y}
///   fingers[i].base.{x, y, theta}
///   fingers[i].joints[j].{q0, offset_angle, stiffness, length}
///   fingers[i].tendons[k].{stiffness, tension, radii[j]} (version 8)
///   synergies.stiffness[k] (version 9)
///   fingers[i].contacts[k].FIELD, fingers[i].joints[j].contacts[k].FIELD with FIELD one of
///     position, surface_offset, normal_tilt, kappa_f, kappa_o, normal_force, friction (unit "1"),
///     surface_stiffness.{x, y, zeta, xy, x_zeta, y_zeta}
/// It points into the grasp it was resolved in and stays valid while that grasp's fingers,
/// joints and contacts are neither added nor removed.
class ParameterRef {
public:
    ParameterRef() = default;
    /// `contact` and `value`: the contact the entry belongs to and which of its values it is.
    ParameterRef(double* entry, double* mirror, Contact* contact = nullptr, ContactValue value = ContactValue::Force)
        : entry_(entry), mirror_(mirror), contact_(contact), value_(value)
    {
    }

    double value() const { return *entry_; }
    /// Sets the value; an off-diagonal of S_p sets both symmetric entries.
    void set(double v) const
    {
        *entry_ = v;
        if (mirror_ != nullptr) {
            *mirror_ = v;
        }
    }
    /// The value is set by hand: a contact's value stops following (setByHand, ContactGeometry.h).
    void stopFollowing() const
    {
        if (contact_ != nullptr) {
            prehensile::setByHand(*contact_, value_);
        }
    }
    /// set() of a value set by hand: set, then stopFollowing().
    void setByHand(double v) const
    {
        set(v);
        stopFollowing();
    }

private:
    double* entry_ = nullptr;
    double* mirror_ = nullptr;
    Contact* contact_ = nullptr;
    ContactValue value_ = ContactValue::Force;
};

/// The parameter at a path, or why there is none.
struct ParameterResolution {
    ParameterRef ref;
    std::string unit;  ///< SI unit of the value: "m", "rad", "1/m", "N", "N/m", "Nm/rad", "N/rad", "kg", "Nm", "m/s^2"
    std::string error; ///< starts with the path up to the bad part, then what is wrong; empty when ok
    /// A value of the object outline: it changes an analysis only through the kappa_o of the
    /// contacts that follow the outline (deriveContactGeometry after setting it).
    bool outline = false;

    bool ok() const { return error.empty(); }
};

/// Resolves `path` in `grasp`, e.g. "fingers[0].joints[1].contacts[0].kappa_o". An error names
/// the first part of the path that does not exist: "fingers[3]: the grasp has 2 fingers
/// (fingers[0] to fingers[1])", "fingers[0].joints[0].kapa_o: unknown parameter (allowed: ...)".
ParameterResolution resolveParameter(Grasp& grasp, std::string_view path);

} // namespace prehensile
