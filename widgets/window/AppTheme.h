#pragma once

namespace prehensile::widgets {

/// The application's light and dark palettes (Fusion style).
class AppTheme {
public:
    static void apply(bool dark);
};

} // namespace prehensile::widgets
