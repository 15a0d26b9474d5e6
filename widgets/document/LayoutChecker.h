#pragma once

#include "collision/LayoutFinding.h"
#include "model/Grasp.h"

#include <QObject>
#include <vector>

namespace prehensile::widgets {

class GraspDocument;

/// Live layout checks: runs checkLayout() on the document's grasp once per event-loop pass after
/// it changed (many drag events, one check) and keeps the findings until the grasp changes again.
/// A grasp equal to the one last checked is not checked again.
class LayoutChecker : public QObject {
    Q_OBJECT
public:
    explicit LayoutChecker(GraspDocument* document, QObject* parent = nullptr);

    /// The findings of the current grasp; checks first if they are stale.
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

    GraspDocument* document_;
    Grasp checked_;
    bool hasChecked_ = false;
    bool stale_ = true;
    bool scheduled_ = false;
    int focused_ = -1;
    std::vector<LayoutFinding> findings_;
};

} // namespace prehensile::widgets
