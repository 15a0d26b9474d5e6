#pragma once

#include "mechanics/Analysis.h"

#include <QString>

namespace prehensile::widgets {

class FullMarginRunner;

/// The load margin's line for a person and its tooltip. The figure is the full model's
/// (fullLoadMargin), with the linear model's beside it and labelled as such: "Load margin 0.61 N
/// towards 221° (full model: loses stable equilibrium) · linear 2.37 N". While the full model is
/// computing the line says so, and the linear figure is never shown alone as the margin.
/// Numbers to three significant digits (the full margin's tolerance is 1e-3), in N and N·mm.
struct MarginSummary {
    QString text;
    QString toolTip; ///< which contact, the moments' models, how it is computed

    static MarginSummary of(const Analysis& analysis, const FullMarginRunner& runner);
};

} // namespace prehensile::widgets
