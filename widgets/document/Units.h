#pragma once

#include <QString>
#include <numbers>
#include <string_view>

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

/// The unit the editor shows a value of SI unit `si` in, and the factor from SI to it: mm for m,
/// ° for rad, g for kg, N·mm for Nm; any other unit as it is (N/m, 1/m, N, ...).
struct DisplayUnit {
    QString unit;
    double perSi = 1.0;
};
inline DisplayUnit displayUnitOf(std::string_view si)
{
    if (si == "m") {
        return {QStringLiteral("mm"), mmPerMetre};
    }
    if (si == "rad") {
        return {QStringLiteral("°"), degPerRad};
    }
    if (si == "kg") {
        return {QStringLiteral("g"), 1e3};
    }
    if (si == "Nm") {
        return {QStringLiteral("N·mm"), 1e3};
    }
    return {QString::fromUtf8(si.data(), static_cast<qsizetype>(si.size())), 1.0};
}

} // namespace prehensile::widgets
