#pragma once

#include "presentation/AnalysisFormat.h"

#include "collision/LayoutFinding.h"
#include "quality/GraspQuality.h"

#include <QObject>

namespace prehensile::widgets {

class GraspDocument;
class LayoutChecker;

/// The verdict as the editor shows it, computed once per change for every view that shows it
/// (the analysis panel's banner, the canvas badge, the status bar): the shown verdict
/// (AnalysisFormat::shownVerdict of the analysis's verdict and the layout's error count), the
/// layout's counts and the grasp quality (force closure, epsilon). Emits changed() once after each
/// new analysis, and after new layout findings only when the shown verdict's error count changes.
class VerdictModel : public QObject {
    Q_OBJECT
public:
    explicit VerdictModel(GraspDocument* document, QObject* parent = nullptr);

    /// The findings the shown verdict counts; null (the default): no layout checks, none counted.
    void setLayoutChecker(LayoutChecker* checker);
    LayoutChecker* layoutChecker() const { return checker_; }

    const AnalysisFormat::ShownVerdict& shown() const { return shown_; }
    const LayoutSummary& layout() const { return layout_; }
    const GraspQuality& quality() const { return quality_; }
    /// The mechanical verdict the shown one is of (the document's analysis).
    Verdict verdict() const { return verdict_; }
    /// Different whenever the shown verdict (its title and colour) is: a style sheet built for one
    /// key stays right until the key changes.
    int key() const;

signals:
    void changed();

private:
    void refreshAnalysis();
    void refreshLayout();

    GraspDocument* document_;
    LayoutChecker* checker_ = nullptr;
    AnalysisFormat::ShownVerdict shown_;
    LayoutSummary layout_;
    GraspQuality quality_;
    Verdict verdict_ = Verdict::Degenerate;
};

} // namespace prehensile::widgets
