#include "SourceDir.h"

const char* const prehensileSourceDir = PREHENSILE_SOURCE_DIR_VALUE;
