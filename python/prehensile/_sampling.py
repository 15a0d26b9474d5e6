"""The Latin hypercube of a study (prehensile.study), made row by row: any rows alone, in memory in
proportion to their number. study.latin_hypercube is this module's."""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional

import numpy as np

if TYPE_CHECKING:
    from prehensile.study import Spec

# A Latin hypercube made row by row. Design i of parameter k lies in stratum pi_k(i) of the count
# strata [s / count, (s + 1) / count), where pi_k is a permutation of 0 .. count - 1 that is
# computed for any i alone: a Feistel network (a bijection of the 2h-bit words, whatever its
# round function) walked along its cycle until it lands below count (cycle walking, a bijection of
# 0 .. count - 1). The round keys come from (seed, k), the place inside the stratum from a hash of
# (seed, k, i): the sample depends on the seed and the count alone, not on the chunks.

_FEISTEL_ROUNDS = 6
_U64 = np.uint64


def _mix(x: np.ndarray) -> np.ndarray:
    """splitmix64's finaliser: a bijective mix of 64-bit words (numpy's uint64 arithmetic wraps)."""
    x = x ^ (x >> _U64(30))
    x = x * _U64(0xBF58476D1CE4E5B9)
    x = x ^ (x >> _U64(27))
    x = x * _U64(0x94D049BB133111EB)
    return x ^ (x >> _U64(31))


def _stratum_permutation(index: np.ndarray, count: int, keys: np.ndarray) -> np.ndarray:
    """pi(index) for a permutation pi of 0 .. count - 1 keyed by `keys` (uint64, one per round)."""
    half = max(1, ((count - 1).bit_length() + 1) // 2)  # the network permutes 0 .. 4^half - 1 >= count
    mask = _U64((1 << half) - 1)
    shift = _U64(half)
    x = index.astype(np.uint64)
    walking = np.arange(len(x))
    while len(walking):
        left, right = x[walking] >> shift, x[walking] & mask
        for key in keys:
            left, right = right, left ^ (_mix(right ^ key) & mask)
        y = (left << shift) | right
        x[walking] = y
        walking = walking[y >= _U64(count)]  # beyond the strata: on along the cycle
    return x


def latin_hypercube(spec: Spec, start: int = 0, stop: Optional[int] = None) -> np.ndarray:
    """Rows start to stop - 1 of the unit Latin hypercube of the sample, (stop - start, P): in every
    column each of the `count` strata [i / count, (i + 1) / count) holds exactly one design of the
    whole sample. Any rows can be made alone, in memory in proportion to their number."""
    stop = spec.count if stop is None else stop
    n = spec.count
    index = np.arange(start, stop, dtype=np.uint64)
    # the place inside the stratum on a grid of 2^-bits: stratum + place is exact in a double, and
    # (stratum + place) / n stays below the stratum's upper end, and below 1, after the rounding
    bits = 50 - n.bit_length()
    u = np.empty((stop - start, len(spec.parameters)))
    for k in range(len(spec.parameters)):
        keys = np.random.SeedSequence([spec.seed, k]).generate_state(_FEISTEL_ROUNDS + 1, np.uint64)
        strata = _stratum_permutation(index, n, keys[:_FEISTEL_ROUNDS])
        place = ((_mix(index ^ keys[_FEISTEL_ROUNDS]) >> _U64(64 - bits)).astype(np.float64) + 0.5) * 2.0**-bits
        u[:, k] = (strata.astype(np.float64) + place) / n
    return u
