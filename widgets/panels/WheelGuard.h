#pragma once

class QWidget;

namespace prehensile::widgets {

/// Makes the mouse wheel change `field` (a spin box, slider or combo box) only while it has the
/// keyboard focus: over an unfocused field the wheel scrolls the panel it sits in, so that
/// scrolling the Properties panel never edits a value on the way (it gets the focus by a click
/// or Tab, not by the wheel).
void wheelOnlyWhenFocused(QWidget* field);

} // namespace prehensile::widgets
