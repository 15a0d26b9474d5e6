#pragma once

#include <QMargins>
#include <QRect>
#include <QSize>

namespace prehensile::widgets {

/// The window's geometry (without its frame) for the first start and for View > Reset Layout:
/// the preferred size where the screen has room for it, else the whole available area
/// (QScreen::availableGeometry: the screen less the desktop's panels), centred in it, its frame
/// included; never smaller than the window's minimum size. A window that asked for more than the
/// screen has (1400 x 1358) put its status bar and dock tabs below a 1280 x 800 screen.
QRect fitWindowToScreen(const QSize& preferred, const QSize& minimum, const QRect& available, const QMargins& frame);

} // namespace prehensile::widgets
