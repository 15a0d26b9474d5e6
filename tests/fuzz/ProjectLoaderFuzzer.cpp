// libFuzzer target: any bytes as a project file, through the loader, the analysis, the layout
// checks and a save (see docs/fuzzing.md). Aborts on the first broken rule.
#include "LoadPipeline.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    const prehensile::PipelineOutcome outcome = prehensile::runLoadPipeline(text);
    if (!outcome.broken.empty()) {
        for (const std::string& rule : outcome.broken) {
            std::fprintf(stderr, "broken: %s\n", rule.c_str());
        }
        std::abort();
    }
    return 0;
}
