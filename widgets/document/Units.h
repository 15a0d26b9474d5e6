#pragma once

#include <numbers>

namespace prehensile::widgets {

/// The core is SI; the editor shows lengths in mm and angles in degrees.
inline constexpr double mmPerMetre = 1000.0;
inline constexpr double degPerRad = 180.0 / std::numbers::pi;

inline double toMm(double metres)
{
    return metres * mmPerMetre;
}
inline double fromMm(double mm)
{
    return mm / mmPerMetre;
}
inline double toDeg(double rad)
{
    return rad * degPerRad;
}
inline double fromDeg(double deg)
{
    return deg / degPerRad;
}

} // namespace prehensile::widgets
