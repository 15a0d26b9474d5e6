#pragma once

#include "canvas/CanvasState.h"

#include <QRectF>

class QPainter;

namespace prehensile::widgets {

/// The background grid in mm (minor and major lines, labelled), the base axes, and a scale bar.
class GridItem {
public:
    void paint(QPainter& painter, const CanvasState& state, const QRectF& viewport) const;
    void paintScaleBar(QPainter& painter, const CanvasState& state, const QRectF& viewport,
                       double metresPerNewton) const;

    /// The smallest of 1, 2, 5 x 10^k (mm) that spans at least `minPx` pixels.
    static double niceStepMm(const ViewTransform& view, double minPx);
    /// The smallest of 1, 2, 5 x 10^k not below x, and the largest not above x (x > 0, finite).
    static double niceAtLeast(double x);
    static double niceAtMost(double x);
};

} // namespace prehensile::widgets
