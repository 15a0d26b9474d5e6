#pragma once

#include "canvas/ContactItem.h"
#include "canvas/FingerItem.h"
#include "canvas/ObjectItem.h"
#include "document/GraspRef.h"

#include <QPointF>
#include <vector>

namespace prehensile::widgets {

/// Finds what a press at a pixel would grab, in the order a user expects: contacts (the
/// smallest targets) first, then link ends (with Shift), outline handles, the object frame, finger bases, link bodies
/// (distal links on top).
class CanvasPicker {
public:
    CanvasPicker(const std::vector<FingerItem>& fingers, const std::vector<ContactItem>& contacts,
                 const ObjectItem& object, const ViewTransform& view);

    GraspRef pick(const QPointF& px, bool shift) const;

    static constexpr double tolerance = 6.0; ///< px

private:
    const std::vector<FingerItem>& fingers_;
    const std::vector<ContactItem>& contacts_;
    const ObjectItem& object_;
    const ViewTransform& view_;
};

} // namespace prehensile::widgets
