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

    // Numbers in words (banner reasons, status bar, tooltips, panels): every number shown to a
    // person is rounded to the digits it has, in the field's display units.

    /// A value known to within `resolution` (same unit): "0" when |value| <= resolution (below what
    /// the analysis resolves), else as many significant digits as value / resolution holds, at
    /// most six: measured(1.2066299999999996, 1e-14) is "1.20663", measured(-8.9e-16, 1e-14) "0".
    static QString measured(double value, double resolution);
    /// What G^fs's force entries are known to, N: the forces' size times the relative rounding
    /// H^fs keeps (Analysis::accuracy.digits, never finer than 1e-14 of the forces).
    static double forceResolution(const Analysis& analysis, const Grasp& grasp);
    /// G^fs in words, forces in N and the moment in N·mm: "(0 N, 1.20663 N, -30 N·mm)".
    static QString wrench(const Analysis& analysis, const Grasp& grasp);
    /// The verdict's reason as the editor shows it: the core's sentence with G^fs rounded to its
    /// resolution in display units and every other number rounded to six significant digits.
    static QString reason(const Analysis& analysis, const Grasp& grasp);
    /// The hints that name the fix (quality/GraspHints, in the editor's words), one a line, each
    /// rounded as reason() is; empty for a stable grasp. A grasp out of equilibrium hears
    /// "Balance Forces (Ctrl+B) ..." first.
    static QString hints(const Analysis& analysis, const Grasp& grasp);
    /// The hints as the banner's reason ends with them: each in a few words (the balance hint in
    /// full, it is one line), after "Hint: "; empty without hints. The full text is for the tooltip.
    static QString hintLine(const Analysis& analysis, const Grasp& grasp);
    /// The first hint in a few words, for the status bar ("Balance Forces: Ctrl+B"); empty without one.
    static QString hintBrief(const Analysis& analysis, const Grasp& grasp);
    /// Every number in `text` written with more than six significant digits, rounded to six
    /// ("-0.030000000000000023 Nm" reads "-0.03 Nm").
    static QString roundNumbers(const QString& text);
    /// A core message about a value in SI restated in the display unit of the field it was typed
    /// in (mm, g, °, N·mm; displayPerSi from SI to it): "expected a number >= 0 m, got -0.005"
    /// reads "expected a number >= 0 mm, got -5 mm". A message in other units is left as it is.
    static QString inDisplayUnits(const QString& message, const QString& displayUnit, double displayPerSi);
};

} // namespace prehensile::widgets
