#pragma once

#include "collision/LayoutFinding.h"
#include "mechanics/Analysis.h"

#include <QColor>
#include <QString>

namespace prehensile::widgets {

/// How the analysis panel writes numbers and names (tests compare against the same text).
class AnalysisFormat {
public:
    /// Six significant digits. Round-off below 1e-12 of `scale` (the size of the quantity it
    /// belongs to, e.g. max |H|) is shown as "0": it is not a digit the analysis resolves.
    static QString number(double value, double scale = 0.0);
    /// A component of a unit vector: four decimals ("0.0001", "-1.0000"; never "-0.0000").
    static QString unitComponent(double value);
    /// Unit of H^fs entry (r, c): N/m, N/rad or Nm/rad.
    static QString stiffnessUnit(int row, int column);
    /// Unit of an eigenvalue, from its eigenvector: N/m when translation dominates, else Nm/rad.
    static QString eigenvalueUnit(const Eigen::Vector3d& eigenvector);
    static QString verdictTitle(Verdict verdict);
    static QColor verdictColour(Verdict verdict);

    /// The verdict as the banner, the status bar and the canvas badge show it: a layout error
    /// comes first ("Layout invalid: 8 errors", the mechanical verdict beneath it in small
    /// type), never a plain stable over a grasp that cannot exist (docs/analysis.md).
    struct ShownVerdict {
        QString title;  ///< e.g. "Stable", "Layout invalid: 8 errors"
        QString detail; ///< beneath it: the mechanical verdict when the layout is invalid, else empty
        QColor colour;
        bool layoutInvalid = false;
    };
    static ShownVerdict shownVerdict(Verdict verdict, const LayoutSummary& layout);
    static QColor layoutInvalidColour() { return {0xa3, 0x1f, 0x5c}; }
};

} // namespace prehensile::widgets
