#pragma once

#include "model/Grasp.h"
#include "model/PaperExample.h"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

namespace prehensile::test {

/// Calls f on every contact of the grasp: base contacts, then link by link.
template <class F> void forEachContact(Grasp& g, F&& f)
{
    for (Finger& finger : g.fingers) {
        for (Contact& c : finger.baseContacts) {
            f(c);
        }
        for (Joint& j : finger.joints) {
            for (Contact& c : j.link.contacts) {
                f(c);
            }
        }
    }
}

/// The Section 6 example (its one definition, model/PaperExample), with its stadium outline.
inline Grasp paperExample()
{
    return prehensile::paperExample();
}

} // namespace prehensile::test
