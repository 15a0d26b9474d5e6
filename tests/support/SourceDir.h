#pragma once
// The checkout's folder, for tests that read the shipped projects and data. It is defined in one
// file (SourceDir.cpp), compiled with the absolute path, so that every other test file compiles to
// the same object in any checkout and a compiler cache shared between checkouts serves it.
extern const char* const prehensileSourceDir;
#define PREHENSILE_SOURCE_DIR prehensileSourceDir
