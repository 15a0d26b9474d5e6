#pragma once
// What the outline imports share (issue 35, item 2): the options, the result, and the listing of
// the closed shapes a drawing holds with the choice among them, for DXF (DxfOutline) and SVG
// (SvgOutline). Qt-free.

#include "model/ObjectShape.h"

#include <optional>
#include <string>
#include <vector>

namespace prehensile {

struct OutlineImportOptions {
    /// Which closed shape to take when the drawing has several: its index among them (from 0), or
    /// for an SVG drawing its element's id; empty: the only one.
    std::string element;
    /// Multiplies every length after the drawing's units are applied.
    double scale = 1.0;
};

/// An imported outline, or the reason there is none (a message naming the entity, the value or
/// the list of shapes to choose from).
struct OutlineImport {
    std::optional<ObjectShape> shape;
    std::string error;
    /// Each closed shape found, in order: "0: LWPOLYLINE (6 segments)", "1: CIRCLE r = 20 mm".
    std::vector<std::string> elements;
};

/// A closed shape found in a drawing.
struct FoundOutline {
    std::string id;   ///< the element's id (SVG), by which --element may pick it; may be empty
    std::string what; ///< how the listing names it: "POLYLINE (8 segments)", "circle \"c1\""
    ObjectShape shape;
};

/// The message for a --scale that is not a positive finite number, or empty.
std::string outlineScaleProblem(double scale);

/// Every length of the shape (radius, semi-axes, placement, vertices, path points) times k.
ObjectShape scaledOutline(ObjectShape shape, double k);

/// The import's end, the same for every drawing: lists `found`, picks the one `options.element`
/// names (its index, or its id when it has one) or the only one, scales it by
/// `metresPerUnit * options.scale` and validates it (validateObjectShape). `noneFound` is the
/// message when there is none; `pickWith` what --element takes in the message ("INDEX",
/// "ID|INDEX").
OutlineImport chooseOutline(const std::vector<FoundOutline>& found, double metresPerUnit,
                            const OutlineImportOptions& options, const std::string& noneFound, const char* pickWith);

/// The drawing kinds import-outline reads.
enum class DrawingKind { Unknown, Svg, Dxf };

/// The kind of the drawing in `file`: by its extension (.svg, .dxf, any case), else by its first
/// bytes (an XML declaration or <svg: SVG; a DXF group code 0 or 999 on the first line: DXF).
DrawingKind drawingKind(const std::string& file);

/// importSvgOutline or importDxfOutline by drawingKind; a drawing of neither kind is refused
/// naming what was expected.
OutlineImport importOutline(const std::string& file, const OutlineImportOptions& options = {});

} // namespace prehensile
