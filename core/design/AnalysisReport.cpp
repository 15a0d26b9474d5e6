#include "design/AnalysisReport.h"

namespace prehensile {

AnalysisReport analysisReport(const Grasp& grasp, const Analysis& analysis, HintReader reader)
{
    AnalysisReport report;
    report.hints = graspHints(grasp, analysis, reader);
    report.layout = summarizeLayout(checkLayout(grasp));
    report.margin = loadMargin(grasp, analysis);
    report.quality = graspQuality(grasp);
    return report;
}

} // namespace prehensile
