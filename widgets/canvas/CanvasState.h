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
};

} // namespace prehensile::widgets
