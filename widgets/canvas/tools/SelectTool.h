#pragma once

#include "canvas/FingerItem.h"
#include "canvas/tools/CanvasMouse.h"
#include "canvas/tools/DragTool.h"
#include "document/GraspRef.h"

#include <QCursor>
#include <memory>
#include <vector>

namespace prehensile::widgets {

class GraspDocument;

/// The canvas's resting state: says what a press would do (the cursor over each target), turns
/// a press on a target into the drag tool for it, and nudges the selection with the arrow keys.
class SelectTool {
public:
    explicit SelectTool(GraspDocument* document);

    QCursor cursorFor(const GraspRef& target, const std::vector<FingerItem>& fingers) const;
    std::unique_ptr<DragTool> press(const GraspRef& target, const CanvasMouse& mouse,
                                    const std::vector<FingerItem>& fingers) const;
    /// Moves the selection one step (dx, dy in {-1, 0, 1}); coarse steps are ten times larger.
    /// Auto-repeated key presses merge into the step that the first press opened.
    bool nudge(const GraspRef& selection, int dx, int dy, bool coarse, bool autoRepeat);

private:
    static Eigen::Vector2d slideAxis(const GraspRef& contact, const std::vector<FingerItem>& fingers);

    GraspDocument* document_;
    int nudgeSerial_ = 0;
};

} // namespace prehensile::widgets
