#include "canvas/CanvasPicker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prehensile::widgets {

namespace {

double distance(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + t * ab);
}

} // namespace

CanvasPicker::CanvasPicker(const std::vector<FingerItem>& fingers, const std::vector<ContactItem>& contacts,
                           const ObjectItem& object, const ViewTransform& view)
    : fingers_(fingers), contacts_(contacts), object_(object), view_(view)
{
}

GraspRef CanvasPicker::pick(const QPointF& px, bool shift) const
{
    // Contacts: the nearest one within reach.
    GraspRef best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const ContactItem& c : contacts_) {
        const double d = distance(px, view_.toPx(c.point()));
        if (d <= ContactItem::handleRadius + tolerance && d < bestDistance) {
            best = c.ref();
            bestDistance = d;
        }
    }
    if (!best.isNone()) {
        return best;
    }
    if (shift) {
        for (const FingerItem& f : fingers_) {
            for (int j = static_cast<int>(f.links().size()) - 1; j >= 0; --j) {
                if (distance(px, view_.toPx(f.links()[j].end)) <= tolerance + 4.0) {
                    return GraspRef::linkEnd(f.index(), j);
                }
            }
        }
    }
    for (std::size_t k = 0; k < object_.handles().size(); ++k) {
        if (distance(px, view_.toPx(object_.handles()[k].point)) <= ObjectItem::outlineHandleRadius + tolerance) {
            return GraspRef::outlineHandle(static_cast<int>(k));
        }
    }
    // The centre of mass before the object frame when it lies apart from it; on the frame's own
    // handle (the default centre of mass) the frame wins and Shift grabs the centre of mass.
    if (object_.hasWeight()) {
        const double toMass = distance(px, view_.toPx(object_.centreOfMass()));
        const double toFrame = distance(px, view_.toPx(object_.origin()));
        if (toMass <= ObjectItem::massHandleRadius + tolerance && (shift || toMass < toFrame)) {
            return GraspRef::centreOfMass();
        }
    }
    if (distance(px, view_.toPx(object_.origin())) <= ObjectItem::handleRadius + tolerance) {
        return GraspRef::object();
    }
    for (const FingerItem& f : fingers_) {
        if (distance(px, view_.toPx(f.basePoint())) <= FingerItem::baseHandleRadius + tolerance) {
            return GraspRef::fingerRef(f.index());
        }
    }
    for (auto f = fingers_.rbegin(); f != fingers_.rend(); ++f) {
        for (int j = static_cast<int>(f->links().size()) - 1; j >= 0; --j) {
            const FingerItem::LinkShape& link = f->links()[j];
            const double reach = 0.5 * FingerItem::linkWidthPx(link, view_) + tolerance * 0.5;
            if (distanceToSegment(px, view_.toPx(link.start), view_.toPx(link.end)) <= reach) {
                return GraspRef::jointRef(f->index(), j);
            }
        }
    }
    return {};
}

} // namespace prehensile::widgets
