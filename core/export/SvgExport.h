#pragma once
// The grasp as a vector drawing (SVG), as the editor's canvas draws it: palm plate, object
// outline, links with their profile segments and pads, joints, contacts with their normals, to
// scale in mm, with an optional legend (verdict and eigenvalues).

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <string>

namespace prehensile {

struct SvgOptions {
    bool legend = true;          ///< the name, verdict and eigenvalues below the drawing
    double marginMm = 5.0;       ///< blank border round the drawing, mm
    double normalLengthMm = 6.0; ///< length of a contact's drawn normal, mm
};

/// The SVG text. Coordinates are mm of the base frame with y turned to point down (SVG's
/// convention): a base point (x, y) m is drawn at (1000 x, -1000 y); the width and height are in
/// mm, so the drawing prints to scale. Each element has an id naming its part
/// ("fingers[0].joints[1]", "fingers[0].joints[1].contacts[0]", "object"). `analysis` is the
/// grasp's (for the legend).
std::string exportSvg(const Grasp& grasp, const Analysis& analysis, const SvgOptions& options = {});

} // namespace prehensile
