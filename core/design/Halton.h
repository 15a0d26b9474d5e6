#pragma once

#include <array>
#include <cstddef>

namespace prehensile {

/// Element k (from 1) of the van der Corput sequence in base b: a point of [0, 1). Point k of a
/// Halton sequence in d dimensions takes base haltonBases<d>()[i] on axis i.
inline double radicalInverse(int k, int b)
{
    double value = 0.0;
    double scale = 1.0 / b;
    for (int n = k; n > 0; n /= b) {
        value += (n % b) * scale;
        scale /= b;
    }
    return value;
}

/// The first N primes: the bases of a Halton sequence, one per axis.
template <std::size_t N> std::array<int, N> haltonBases()
{
    std::array<int, N> primes{};
    std::size_t found = 0;
    for (int n = 2; found < N; ++n) {
        bool prime = true;
        for (int d = 2; d * d <= n; ++d) {
            prime = prime && n % d != 0;
        }
        if (prime) {
            primes[found++] = n;
        }
    }
    return primes;
}

} // namespace prehensile
