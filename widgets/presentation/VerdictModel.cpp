#include "presentation/VerdictModel.h"

#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"

namespace prehensile::widgets {

VerdictModel::VerdictModel(GraspDocument* document, QObject* parent) : QObject(parent), document_(document)
{
    connect(document_, &GraspDocument::analysisChanged, this, &VerdictModel::refreshAnalysis);
    refreshAnalysis();
}

void VerdictModel::setLayoutChecker(LayoutChecker* checker)
{
    if (checker_ != nullptr) {
        disconnect(checker_, nullptr, this, nullptr);
    }
    checker_ = checker;
    if (checker_ != nullptr) {
        connect(checker_, &LayoutChecker::findingsChanged, this, &VerdictModel::refreshLayout);
    }
    layout_ = checker_ != nullptr ? summarizeLayout(checker_->findings()) : LayoutSummary{};
    shown_ = AnalysisFormat::shownVerdict(verdict_, layout_);
    emit changed();
}

int VerdictModel::key() const
{
    // The verdict and the error count that puts the layout's title over it; never 0, which a
    // QObject property that was never set reads as.
    return 1 + static_cast<int>(verdict_) + 16 * layout_.errors;
}

void VerdictModel::refreshAnalysis()
{
    verdict_ = document_->analysis().verdict;
    quality_ = graspQuality(document_->grasp());
    layout_ = checker_ != nullptr ? summarizeLayout(checker_->findings()) : LayoutSummary{};
    shown_ = AnalysisFormat::shownVerdict(verdict_, layout_);
    emit changed();
}

void VerdictModel::refreshLayout()
{
    const LayoutSummary layout = summarizeLayout(checker_->findings());
    const bool shownChanges = layout.errors != layout_.errors;
    layout_ = layout;
    if (shownChanges) {
        shown_ = AnalysisFormat::shownVerdict(verdict_, layout_);
        emit changed();
    }
}

} // namespace prehensile::widgets
