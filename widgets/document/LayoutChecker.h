#pragma once

#include "collision/LayoutFinding.h"
#include "model/Grasp.h"

#include <QObject>

class QTimer;
#include <vector>

namespace prehensile::widgets {

class GraspDocument;

/// Live layout checks: runs checkLayout() on the document's grasp once per event-loop pass after
/// it changed (many drag events, one check) and keeps the findings until the grasp changes again.
/// A grasp equal to the one last checked is not checked again. When a check takes longer than
/// slowCheckMs (hundreds of links and contacts), it leaves the drag path: the findings shown stay
/// those of the last check until the edits pause for pauseMs, and then the check runs.
class LayoutChecker : public QObject {
    Q_OBJECT
public:
    explicit LayoutChecker(GraspDocument* document, QObject* parent = nullptr);

    static constexpr double slowCheckMs = 8.0;
    static constexpr int pauseMs = 150;

    /// The findings of the current grasp; checks first if they are stale (unless checks are slow:
    /// then the last findings, until the edits pause).
    const std::vector<LayoutFinding>& findings();
    int errorCount();
    int warningCount();
    /// Checks now if stale (tests call this instead of spinning the event loop).
    void checkNow();

    /// The finding the user picked in the Checks dock (-1: none); the canvas emphasises its parts.
    int focusedFinding() const { return focused_; }
    void setFocusedFinding(int index);

signals:
    void findingsChanged();
    void focusChanged();

private:
    void markStale();
    void check();
    bool slow() const;

    GraspDocument* document_;
    QTimer* pause_;
    double lastCheckMs_ = 0.0;
    Grasp checked_;
    bool hasChecked_ = false;
    bool stale_ = true;
    bool scheduled_ = false;
    int focused_ = -1;
    std::vector<LayoutFinding> findings_;
};

} // namespace prehensile::widgets
