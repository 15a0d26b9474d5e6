// Compiled as if it were a file of core/mechanics (the include path of prehensile-core-mechanics):
// quality sits above mechanics, so this include must not be found (tests/layers/CMakeLists.txt).
#include "quality/LoadMargin.h"
