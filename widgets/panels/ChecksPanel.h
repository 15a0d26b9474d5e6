#pragma once

#include <QWidget>

class QLabel;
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

private:
    void rebuild();

    GraspDocument* document_;
    LayoutChecker* checker_;
    QLabel* summary_;
    QTreeWidget* list_;
};

} // namespace prehensile::widgets
