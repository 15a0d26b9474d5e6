#pragma once

#include "canvas/ViewTransform.h"

#include <Eigen/Core>
#include <QColor>

class QPainter;

namespace prehensile::widgets::OverlayPainting {

/// An arrow from `from` to `to` (pixels) with a filled head of `head` px.
void arrow(QPainter& painter, const QPointF& from, const QPointF& to, const QColor& colour, double width,
           double head = 9.0);

/// A circular arc of `radiusPx` about `centre` (pixels) sweeping `sweepRad` (> 0 counter-clockwise on
/// screen, i.e. in the model's positive sense) from `startRad`, with an arrow head at its end.
void momentArc(QPainter& painter, const QPointF& centre, double radiusPx, double startRad, double sweepRad,
               const QColor& colour, double width);

/// A colour for a signed effect: blue when it raises the eigenvalue, red when it lowers it, its
/// saturation growing with |relative| in [0, 1].
QColor effectColour(double signedEffect, double relative);

} // namespace prehensile::widgets::OverlayPainting
