#pragma once

#include "model/Grasp.h"

#include <QColor>
#include <QPixmap>

namespace prehensile::widgets {

/// A grasp drawn small, fitted to a square of `size` px: the object outline filled, each link a
/// line from its joint, the contacts as dots (a Plan thumbnail).
QPixmap planThumbnail(const Grasp& grasp, int size, const QColor& ink, const QColor& fill, const QColor& contact);

} // namespace prehensile::widgets
