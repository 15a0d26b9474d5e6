#pragma once

#include "mechanics/Analysis.h"

#include <QStringList>
#include <QWidget>
#include <optional>

class QLabel;
class QScrollArea;
class QTableWidget;

namespace prehensile::widgets {

class FullMarginRunner;
class GraspDocument;
class LayoutChecker;
class VerdictModel;

/// The live analysis: a verdict banner in colour, G^fs, H^fs, the eigenvalues with units and
/// their eigenvectors, and the joint torques. On a degenerate grasp it shows the core's
/// problems and no numbers. Redraws on analysisChanged only; it computes nothing itself.
class AnalysisPanel : public QWidget {
    Q_OBJECT
public:
    explicit AnalysisPanel(GraspDocument* document, QWidget* parent = nullptr);

    QTableWidget* wrenchTable() const { return wrench_; }
    QTableWidget* stiffnessTable() const { return stiffness_; }
    QTableWidget* eigenTable() const { return eigen_; }
    QTableWidget* torqueTable() const { return torques_; }
    /// The height the panel needs, at this width, to show the verdict, the lines beneath it,
    /// the three eigenvalues and H^fs without scrolling (the window's default layout gives it).
    int heightThroughStiffness(int width) const;
    QString bannerText() const;
    /// The small line beneath the banner: the mechanical verdict when the layout is invalid.
    QString bannerDetailText() const;
    /// The banner counts the layout: with a checker, a layout error is shown first.
    void setLayoutChecker(LayoutChecker* checker);
    /// The verdict model the banner and the quality line show (the one the window's views share);
    /// until one is given, the panel's own.
    void setVerdictModel(VerdictModel* model);
    QString problemsText() const;
    /// The force-closure line ("Force closure: yes · ε L1 ..." or "Force closure: no: why").
    QString qualityText() const;
    /// The load margin's summary (MarginSummary), one line: "Load margin 0.61 N towards 221° (full
    /// model: loses stable equilibrium) · linear 2.37 N", "Load margin: computing the full model… ·
    /// linear 2.37 N" or "Load margin: none (the grasp is ...)".
    QString marginText() const;

    /// Sizes the numbers are shown relative to (see AnalysisFormat::number).
    struct Scales {
        double stiffness = 0.0; ///< max |H^fs|
        double force = 0.0;     ///< sum of the normal forces
        double torque = 0.0;    ///< max |tau_a|
    };
    static Scales scalesOf(const Analysis& analysis, const Grasp& grasp);

private:
    void showAnalysis();
    void showMargin();

    GraspDocument* document_;
    QLabel* banner_;
    QLabel* bannerDetail_;
    VerdictModel* verdict_ = nullptr;
    int shownKey_ = -1; ///< the VerdictModel::key the banner's style sheets are for
    QLabel* reason_;
    QLabel* problems_;
    QLabel* quality_;
    QLabel* margin_;
    FullMarginRunner* marginRunner_ = nullptr;
    QWidget* numbers_;
    QScrollArea* scroll_ = nullptr;
    QTableWidget* wrench_;
    QTableWidget* stiffness_;
    QTableWidget* eigen_;
    QTableWidget* torques_;
    QStringList shownFingerNames_;
    bool heightsFitted_ = false;
};

} // namespace prehensile::widgets
