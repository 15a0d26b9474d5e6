#pragma once
// Object outlines from DXF drawings (issue 35, item 2), read with dxflib (libdxflib-dev). Qt-free.

#include "import/OutlineImport.h"

#include <istream>
#include <string>

namespace prehensile {

/// The closed shapes of a DXF drawing, in its units ($INSUNITS: unitless, inches, feet, mm, cm
/// or m; unitless is taken as mm): a closed LWPOLYLINE or POLYLINE becomes a path of lines and
/// arcs (a bulge b is an arc of sweep 4 atan(b)); a CIRCLE the exact circle, placed at its
/// centre; a whole ELLIPSE the exact ellipse, placed at its centre along its major axis; a closed SPLINE a path of
/// Beziers (SplineBeziers.h); LINEs, ARCs and open SPLINEs that join end to end (within 1e-9 of the drawing's size)
/// into a loop a path. The text is checked first (DxfGroupCheck.h). The chosen shape must pass validateObjectShape; its
/// message is the error otherwise.
OutlineImport importDxfOutline(const std::string& file, const OutlineImportOptions& options = {});
/// The same from a stream of the drawing's text (the fuzzer's way in).
OutlineImport importDxfOutline(std::istream& drawing, const OutlineImportOptions& options = {});

} // namespace prehensile
