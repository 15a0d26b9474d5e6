#include "window/ScreenFit.h"

#include <algorithm>

namespace prehensile::widgets {

QRect fitWindowToScreen(const QSize& preferred, const QSize& minimum, const QRect& available, const QMargins& frame)
{
    const QSize room(available.width() - frame.left() - frame.right(),
                     available.height() - frame.top() - frame.bottom());
    const QSize size = preferred.boundedTo(room).expandedTo(minimum);
    QRect r(QPoint(0, 0), size);
    // Centred in the room; a window larger than the room (a screen below the minimum) starts at
    // its top left, so that the title bar and the menus stay on the screen.
    const int x = available.left() + frame.left() + std::max((room.width() - size.width()) / 2, 0);
    const int y = available.top() + frame.top() + std::max((room.height() - size.height()) / 2, 0);
    r.moveTopLeft(QPoint(x, y));
    return r;
}

} // namespace prehensile::widgets
