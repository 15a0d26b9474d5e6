#pragma once

#include "canvas/CanvasPalette.h"
#include "canvas/ViewTransform.h"
#include "document/GraspRef.h"

namespace prehensile::widgets {

/// What every item needs to paint itself: the view, the colours, and what is hovered or selected.
struct CanvasState {
    ViewTransform view;
    CanvasPalette palette;
    GraspRef hover;
    GraspRef selection;
    bool shiftHeld = false;
    /// The force arrows' scale, m per N (0: a fixed length), that of every contact on the canvas.
    double metresPerNewton = 0.0;
};

} // namespace prehensile::widgets
