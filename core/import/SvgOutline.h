#pragma once
// Object outlines from SVG drawings (issue 35, item 2), read with SVG++ (libsvgpp-dev) over
// libxml2. Qt-free.

#include "import/OutlineImport.h"

#include <string>

namespace prehensile {

/// The largest SVG drawing read, bytes: past it the file is refused before it is parsed.
inline constexpr std::size_t maxSvgBytes = 64u * 1024u * 1024u;

/// The closed shapes of an SVG drawing, in the object frame: the drawing's user space with y
/// turned up (the object's origin is the user space's), in metres from the root's width, height
/// and viewBox (mm, cm, in, pt, pc, px = 1/96 in; a number without units is mm; without a
/// viewBox a user unit is 1 mm; em, ex, % and other units are refused). Read: <path> (M, L, H,
/// V, C, S, Q, T, A, Z, absolute and relative; quadratics raised to cubics exactly; an
/// elliptical arc that is circular after the transforms stays a circular arc, another becomes
/// cubic Beziers of at most an eighth of a turn, off the ellipse by at most 4.3e-6 of its larger
/// semi-axis), <rect> (rx, ry), <polygon>, <polyline> (closed when it ends where it starts),
/// <circle> and <ellipse> (the exact circle or ellipse under any transform, a circle where the
/// transform keeps it round) inside <g> and the nested transforms. Each closed subpath is a
/// shape; --element takes its index or its element's id. Malformed input is refused naming the
/// line, the element and the attribute.
OutlineImport importSvgOutline(const std::string& file, const OutlineImportOptions& options = {});
/// The same from the drawing's text (the fuzzer's way in).
OutlineImport importSvgOutlineText(const std::string& text, const OutlineImportOptions& options = {});

} // namespace prehensile
