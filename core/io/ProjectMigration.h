#pragma once

#include "io/JsonDocument.h"
#include "io/ProjectFile.h"

namespace prehensile {

/// The oldest format version this build still reads (through migrate).
inline constexpr int oldestProjectFormatVersion = 1;

/// Checks the "format" and "version" keys of a parsed project and returns the version.
/// Throws FieldError for another format or a version outside oldest..projectFormatVersion.
int projectFormatVersionOf(const Json& document);

/// Lifts a document of version `fromVersion` to projectFormatVersion, one version per step,
/// so the reader only ever sees the current layout. Each step is a pure JSON rewrite (rename
/// a key, fill in a new default); checking stays with the reader. Throws std::invalid_argument
/// for a version outside oldestProjectFormatVersion..projectFormatVersion.
Json migrate(Json document, int fromVersion);

} // namespace prehensile
