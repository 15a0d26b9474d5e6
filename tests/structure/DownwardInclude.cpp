// Compiled as if it were a file of core/mechanics (the include path of prehensile-core-mechanics):
// its own folder and the folders below it are found, so the upward probe fails for its layer alone.
#include "geometry/ContactGeometry.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"

namespace prehensile {

int downwardIncludeProbe()
{
    return static_cast<int>(Grasp{}.fingers.size());
}

} // namespace prehensile
