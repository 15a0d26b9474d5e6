// libFuzzer target: any bytes as an SVG drawing, through the outline import (docs/fuzzing.md).
// Every input must end in one of two clean outcomes: refused with a message, or an outline that
// validates and whose closest points and tessellation are finite. Aborts on anything else.
#include "geometry/ObjectOutline.h"
#include "import/SvgOutline.h"
#include "model/Validation.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string drawing(reinterpret_cast<const char*>(data), size);
    prehensile::OutlineImportOptions options;
    options.element = "0"; // the first closed shape when there are several
    const prehensile::OutlineImport r = prehensile::importSvgOutlineText(drawing, options);
    if (!r.shape) {
        if (r.error.empty()) {
            std::fprintf(stderr, "broken: refused without a message\n");
            std::abort();
        }
        return 0;
    }
    if (!prehensile::validateObjectShape(*r.shape).empty()) {
        std::fprintf(stderr, "broken: an imported outline that does not validate\n");
        std::abort();
    }
    const prehensile::ObjectOutline outline(*r.shape, prehensile::Pose2{});
    const prehensile::OutlinePoint p = outline.closestPoint({0.001, 0.002});
    if (!p.point.allFinite() || !std::isfinite(p.curvature) || outline.tessellate(1e-6).size() < 3) {
        std::fprintf(stderr, "broken: an imported outline with non-finite geometry\n");
        std::abort();
    }
    return 0;
}
