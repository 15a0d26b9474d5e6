#pragma once

#include <Eigen/Core>
#include <QCursor>

namespace prehensile::widgets {

/// Cursors that say what a drag will do.
class CanvasCursors {
public:
    /// A circular arrow: the drag turns a revolute joint.
    static QCursor rotate();
    /// A double arrow along `direction` (model coordinates): the drag slides along it.
    static QCursor along(const Eigen::Vector2d& direction);
};

} // namespace prehensile::widgets
