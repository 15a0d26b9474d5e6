#pragma once

#include "model/Grasp.h"

namespace prehensile {

/// The numerical example of Section 6 of the paper (Yamada and Yamamoto), as the reading notes
/// reconstruct it: two fingers of two revolute joints (k = 10 Nm/rad, links 30 mm, 8 mm thick)
/// round a stadium of end radius 10 mm, contacts 15 mm along each link on 5 mm surfaces, kappa_o
/// 100 1/m, kappa_f 200 1/m, S_p = diag(500 N/m, 500 N/m, 10 Nm/rad), normal forces 2 N. H^fs
/// reproduces eq. (41).
///
/// The one definition of it: the editor (its start-up example when the file is missing, the
/// geometry of File > New), the tests, and projects/paper-example.grasp.json, which a test checks
/// is exactly this grasp.
Grasp paperExample();

} // namespace prehensile
