#pragma once

#include "collision/LayoutFinding.h"

#include <QWidget>
#include <vector>

class QLabel;
class QTimer;
class QTreeWidget;

namespace prehensile::widgets {

class GraspDocument;
class LayoutChecker;

/// The Checks dock: every layout finding of the current grasp (severity, what, where), updated
/// live as the grasp changes. Clicking a finding selects its first part in the document and
/// emphasises all its parts on the canvas.
class ChecksPanel : public QWidget {
    Q_OBJECT
public:
    ChecksPanel(GraspDocument* document, LayoutChecker* checker, QWidget* parent = nullptr);

    /// Does what clicking row `index` does (tests call it).
    void activateFinding(int index);
    int rowCount() const;

    /// A burst of changes (a drag) rebuilds the list at once and then at most once per this many
    /// milliseconds, the last change included; hidden, it rebuilds when shown.
    static constexpr int coalesceMs = 100;

private:
    void requestRebuild();
    void rebuild();

    GraspDocument* document_;
    LayoutChecker* checker_;
    QLabel* summary_;
    QTreeWidget* list_;
    QTimer* coalesce_;
    bool pending_ = false;
    std::vector<LayoutFinding> shown_; ///< the findings the rows show, in row order
};

} // namespace prehensile::widgets
