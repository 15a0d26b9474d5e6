#pragma once
// The checks of a DXF drawing's groups that dxflib does not make, run over the text before dxflib
// reads it (import/DxfOutline.h).

#include <istream>
#include <string>

namespace prehensile {

/// What is wrong with the drawing's group pairs, naming the line of the value, or empty. Each
/// group is read as dxflib reads it (the code by strtol, so a code line of no digits is code 0):
/// - no line may pass 1000 bytes (dxflib would split it and pair the groups otherwise);
/// - a real-valued group (codes 10-59, 110-149, 210-239) must hold a finite number (dxflib reads
///   "nan" or "1e999" as they come, or as 0);
/// - a count dxflib allocates for before it reads the items (an LWPOLYLINE's vertices, group 90; a
///   SPLINE's knots, control points and fit points, 72 to 74; a LEADER's vertices, 76) may not
///   pass what an outline can use: a hostile count would otherwise take gigabytes;
/// - an LWPOLYLINE has as many vertices as it declares (dxflib makes up missing ones at (0, 0));
/// - the drawing ends with the pair 0 / EOF (a truncated drawing does not).
/// Reads the stream line by line, holding one pair at a time.
std::string dxfGroupFault(std::istream& drawing);

} // namespace prehensile
