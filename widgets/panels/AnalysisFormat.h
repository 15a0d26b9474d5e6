#pragma once

#include "mechanics/Analysis.h"

#include <QColor>
#include <QString>

namespace prehensile::widgets {

/// How the analysis panel writes numbers and names (tests compare against the same text).
class AnalysisFormat {
public:
    /// Six significant digits; exact zeros as "0".
    static QString number(double value);
    /// Unit of H^fs entry (r, c): N/m, N/rad or Nm/rad.
    static QString stiffnessUnit(int row, int column);
    /// Unit of an eigenvalue, from its eigenvector: N/m when translation dominates, else Nm/rad.
    static QString eigenvalueUnit(const Eigen::Vector3d& eigenvector);
    static QString verdictTitle(Verdict verdict);
    static QColor verdictColour(Verdict verdict);
};

} // namespace prehensile::widgets
