#include "TestGrasps.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>
#include <iostream>

using namespace prehensile;

TEST(PaperExample, Print)
{
    const Analysis a = analyze(test::paperExample());
    std::cout.precision(10);
    std::cout << verdictName(a.verdict) << " " << a.reason << "\nG " << a.wrench.transpose() << "\nH\n"
              << a.stiffness << "\nlambda " << a.eigenvalues.transpose() << "\nV\n"
              << a.eigenvectors << "\n";
    for (const auto& f : a.fingers) {
        std::cout << "tau " << f.jointTorques.transpose() << "\n";
    }
    for (const auto& s : a.sensitivities) {
        std::cout << parameterPath(s) << " b " << s.direction.transpose() << " dl "
                  << s.eigenvalueDerivatives.transpose() << "\n";
    }
}
