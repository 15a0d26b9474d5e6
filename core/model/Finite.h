#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace prehensile {

/// Bit 63 of the result is set exactly when v is an infinity or a NaN: 1 added to v's exponent
/// field carries into the sign bit only when the field is all ones. An OR of these over many
/// values tells whether every one is finite in integer operations, with no compare and branch per
/// value, which the compiler vectorises (the analysis tests every input and output of every
/// design: docs/python.md, "Speed").
constexpr std::uint64_t nonFiniteCarry(double v)
{
    constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
    constexpr std::uint64_t exponentOne = 0x0010000000000000ULL;
    return (std::bit_cast<std::uint64_t>(v) & exponent) + exponentOne;
}

/// Whether an OR of nonFiniteCarry values came from finite values only.
constexpr bool noNonFinite(std::uint64_t carries)
{
    return (carries >> 63) == 0;
}

/// Whether every one of count doubles from data is finite.
inline bool allFiniteValues(const double* data, std::ptrdiff_t count)
{
    std::uint64_t carries = 0;
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        carries |= nonFiniteCarry(data[i]);
    }
    return noNonFinite(carries);
}

/// Whether every entry of a dense Eigen matrix or vector (contiguous storage) is finite.
template <class Dense> bool allFiniteEntries(const Dense& m)
{
    return allFiniteValues(m.data(), static_cast<std::ptrdiff_t>(m.size()));
}

} // namespace prehensile
