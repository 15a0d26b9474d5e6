#pragma once

#include "io/SafeWrite.h"
#include "model/Grasp.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// The project file format (docs/file-format.md): JSON, SI units, an integer format version.
inline constexpr int projectFormatVersion = 9;
inline constexpr std::size_t maxProjectFileBytes = std::size_t{4} * 1024 * 1024;
/// Most vertices a rounded-polygon outline may have.
inline constexpr std::size_t maxOutlineVertices = GraspLimits::maxOutlineVertices;
/// Longest name (of the grasp or of a finger) and description, in bytes of UTF-8. With the
/// counts of GraspLimits they keep the canonical text of any grasp that loads far below
/// maxProjectFileBytes, so whatever loads also saves to a file that loads.
inline constexpr std::size_t maxNameBytes = GraspLimits::maxNameBytes;
inline constexpr std::size_t maxDescriptionBytes = GraspLimits::maxDescriptionBytes;

/// Why a project could not be read. `path` names the field as a JSON path
/// ("fingers[1].joints[0].stiffness"), empty for problems of the whole file; `message` is the
/// full line to show, e.g. "fingers[1].joints[0].stiffness: expected a positive number, got -3".
struct ProjectFileError {
    std::string path;
    std::string message;
};

/// Either a grasp or the error; never a half-loaded grasp. `notes` are the values the loader
/// changed, one line each naming the field (a kappa_o that follows the outline is taken from it):
/// the grasp differs from the file's text, and an editor shows it as modified.
struct LoadResult {
    std::optional<Grasp> grasp;
    ProjectFileError error;
    std::vector<std::string> notes;

    bool ok() const { return grasp.has_value(); }
};

/// Parses a project from its text. Rejects unknown format versions, unknown keys, wrong types,
/// non-finite numbers and values the model does not accept (see validateGrasp), naming the field.
/// A contact with kappa_o_from_outline takes kappa_o from the outline (a note when it differs).
LoadResult parseProject(const std::string& text);

/// Reads and parses a file. Every message names the file: file-level errors (missing, unreadable,
/// too large) as `cannot open "x.json": ...`, errors in its text as parseProject's message after
/// the file's path and a colon (`x.json: line 4, column 10: JSON syntax error: ...`); the error's
/// `path` is the field's, as parseProject's.
LoadResult loadProjectFile(const std::string& filePath);

/// The canonical text of a project: stable key order, 2-space indent, numbers that read back
/// exactly, a final newline. parseProject(serializeProject(g)) == g for every grasp that loads,
/// that is a valid grasp whose outline sets only the fields of its kind.
std::string serializeProject(const Grasp& grasp);

/// Writes the canonical text of a project through writeFileSafely, and only a text that parses
/// back to the same grasp: a project that would not open again is refused before the disk is
/// touched, and the bytes read back from the disk are parsed again before they replace the file.
SafeWriteResult saveProjectFile(const std::string& filePath, const Grasp& grasp);

} // namespace prehensile
