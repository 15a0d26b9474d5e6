#include "canvas/FingerItem.h"

#include "canvas/SpriteCache.h"
#include "geometry/LinkSurface.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {

Eigen::Vector2d origin(const Transform2& t)
{
    return t.topRightCorner<2, 1>();
}

Eigen::Vector2d xAxis(const Transform2& t)
{
    return t.block<2, 1>(0, 0);
}

/// Chords along a pad's surface when drawn.
constexpr int padDrawSegments = 16;

QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

} // namespace

void FingerItem::syncWithModel(const Finger& finger, int index)
{
    index_ = index;
    frames_ = fingerFrames(finger);
    base_ = origin(frames_.base);
    baseAxis_ = xAxis(frames_.base);
    links_.clear();
    Transform2 end = frames_.base;
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Joint& joint = finger.joints[j];
        const Transform2& frame = frames_.joints[j];
        LinkShape link;
        link.type = joint.type;
        link.start = origin(frame);
        link.axis = xAxis(frame);
        link.end = link.start + joint.link.length * link.axis;
        link.railStart = origin(end * rotation(joint.offsetAngle));
        link.thickness = joint.link.thickness;
        // The profile segments and the pads of pinned contacts (linkPads), drawn alike.
        for (const LinkPad& pad : linkPads(joint.link)) {
            std::vector<Eigen::Vector2d> outline = pad.surface.bodyOutline(padDrawSegments);
            for (Eigen::Vector2d& q : outline) {
                q = frame.topLeftCorner<2, 2>() * q + frame.topRightCorner<2, 1>();
            }
            link.pads.push_back(std::move(outline));
            if (pad.segment >= 0) {
                const ProfileSegment& s = joint.link.profile[static_cast<std::size_t>(pad.segment)];
                const SurfaceMaterial& m = s.material ? *s.material : joint.link.surface;
                link.rigidPads.push_back(m.rigid[0] || m.rigid[1] || m.rigid[2]);
            } else {
                link.rigidPads.push_back(joint.link.contacts[static_cast<std::size_t>(pad.contact)].anyRigid());
            }
        }
        links_.push_back(link);
        end = frame * translation(Eigen::Vector2d(joint.link.length, 0.0));
    }
}

double FingerItem::linkWidthPx(const LinkShape& link, const ViewTransform& view)
{
    return std::max(view.toPxLength(link.thickness), 4.0);
}

void FingerItem::paint(QPainter& painter, const CanvasState& state) const
{
    for (int j = 0; j < static_cast<int>(links_.size()); ++j) {
        paintLink(painter, state, j);
    }
    paintBase(painter, state);
    for (int j = 0; j < static_cast<int>(links_.size()); ++j) {
        paintJoint(painter, state, j);
    }
}

void FingerItem::paintLink(QPainter& painter, const CanvasState& state, int joint) const
{
    const LinkShape& link = links_[joint];
    const ViewTransform& v = state.view;
    const CanvasPalette& p = state.palette;
    const QPointF a = v.toPx(link.start);
    const QPointF b = v.toPx(link.end);
    const double width = linkWidthPx(link, v);
    const bool selected = (state.selection.kind == RefKind::Joint || state.selection.kind == RefKind::LinkEnd) &&
                          state.selection.finger == index_ && state.selection.joint == joint;
    const bool hovered = (state.hover.kind == RefKind::Joint || state.hover.kind == RefKind::LinkEnd) &&
                         state.hover.finger == index_ && state.hover.joint == joint;
    const bool fingerSelected = state.selection.kind == RefKind::Finger && state.selection.finger == index_;

    if (link.type == JointType::Prismatic) {
        // The rail the slider runs on, from q = 0 to the joint.
        QPen rail(withAlpha(p.linkStroke, 150), std::max(2.0, width * 0.35), Qt::SolidLine, Qt::FlatCap);
        painter.setPen(rail);
        painter.drawLine(v.toPx(link.railStart), a);
    }
    // The body: one rounded rectangle along the link, filled and outlined (cheaper than stroking
    // wide pens, which matters when a drag repaints every frame).
    const QPointF d = b - a;
    const double length = std::hypot(d.x(), d.y());
    painter.save();
    painter.translate(a);
    painter.rotate(std::atan2(d.y(), d.x()) * 180.0 / M_PI);
    const double r = 0.5 * width;
    if (selected || hovered || fingerSelected) {
        const QColor glow = selected || fingerSelected ? withAlpha(p.selection, 110) : withAlpha(p.hover, 120);
        painter.setPen(Qt::NoPen);
        painter.setBrush(glow);
        painter.drawRoundedRect(QRectF(-r - 4.0, -r - 4.0, length + width + 8.0, width + 8.0), r + 4.0, r + 4.0);
    }
    // The box the layout checks and closing use: [0, length] x [-thickness/2, thickness/2].
    painter.setPen(QPen(p.linkStroke, 1.4));
    painter.setBrush(p.linkFill);
    painter.drawRect(QRectF(0.0, -r, length, width));
    // The link axis.
    painter.setPen(QPen(withAlpha(p.linkStroke, 90), 1.0, Qt::DashLine));
    painter.drawLine(QPointF(0.0, 0.0), QPointF(length, 0.0));
    painter.restore();
    // The pads, exactly as the layout sees them (too small to see below a few px: skipped).
    if (width >= 6.0) {
        // A springy pad in the link's colour; a rigid one (some axis of S_p rigid) solid in the
        // outline's colour, so the two read apart at a glance (docs/gui.md).
        painter.setPen(QPen(p.linkStroke, 1.2));
        for (std::size_t k = 0; k < link.pads.size(); ++k) {
            QPolygonF polygon;
            for (const Eigen::Vector2d& q : link.pads[k]) {
                polygon << v.toPx(q);
            }
            painter.setBrush(k < link.rigidPads.size() && link.rigidPads[k] ? p.linkStroke : p.linkFill);
            painter.drawPolygon(polygon);
        }
    }
    painter.setBrush(Qt::NoBrush);

    // The link end handle: shown when it can be grabbed (Shift) or is in use.
    const bool endActive = (state.hover.kind == RefKind::LinkEnd || state.selection.kind == RefKind::LinkEnd) &&
                           (state.hover.finger == index_ || state.selection.finger == index_) &&
                           (state.hover.joint == joint || state.selection.joint == joint);
    if (state.shiftHeld || endActive) {
        painter.setPen(QPen(endActive ? p.selection : p.linkStroke, 1.5));
        painter.setBrush(p.jointFill);
        painter.drawRect(QRectF(b.x() - 4.0, b.y() - 4.0, 8.0, 8.0));
        painter.setBrush(Qt::NoBrush);
    }
}

void FingerItem::paintJoint(QPainter& painter, const CanvasState& state, int joint) const
{
    const LinkShape& link = links_[joint];
    const ViewTransform& v = state.view;
    const CanvasPalette& p = state.palette;
    const QPointF a = v.toPx(link.start);
    const double r = std::clamp(0.55 * linkWidthPx(link, v), 4.5, 14.0);
    painter.setPen(QPen(p.jointStroke, 1.6));
    painter.setBrush(p.jointFill);
    if (link.type == JointType::Revolute) {
        SpriteCache::drawDisc(painter, a, r, p.jointFill, p.jointStroke, 1.6, 1.8);
    } else {
        painter.save();
        painter.translate(a);
        painter.rotate(-std::atan2(link.axis.y(), link.axis.x()) * 180.0 / M_PI);
        painter.drawRect(QRectF(-r * 1.2, -r * 0.8, 2.4 * r, 1.6 * r));
        painter.drawLine(QPointF(-r * 0.6, 0.0), QPointF(r * 0.6, 0.0));
        painter.restore();
    }
    painter.setBrush(Qt::NoBrush);
}

void FingerItem::paintBase(QPainter& painter, const CanvasState& state) const
{
    const ViewTransform& v = state.view;
    const CanvasPalette& p = state.palette;
    const QPointF b = v.toPx(base_);
    const bool selected = state.selection.kind == RefKind::Finger && state.selection.finger == index_;
    const bool hovered = state.hover.kind == RefKind::Finger && state.hover.finger == index_;
    // Around the first joint when it sits on the base, so the mount shows behind it.
    double r = baseHandleRadius;
    if (!links_.empty() && (links_.front().railStart - base_).norm() < 1e-9) {
        r = std::max(r, std::clamp(0.55 * linkWidthPx(links_.front(), v), 4.5, 14.0) + 3.5);
    }
    if (selected || hovered) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(selected ? withAlpha(p.selection, 90) : withAlpha(p.hover, 110));
        painter.drawEllipse(b, r + 5.0, r + 5.0);
    }
    // A mount: a square turned with the base frame, hatched like a fixed support.
    painter.save();
    painter.translate(b);
    painter.rotate(-std::atan2(baseAxis_.y(), baseAxis_.x()) * 180.0 / M_PI);
    painter.setPen(QPen(p.palmStroke, 1.5));
    painter.setBrush(p.palmFill);
    painter.drawRect(QRectF(-r, -r, 2.0 * r, 2.0 * r));
    painter.setPen(QPen(p.palmStroke, 1.0));
    for (int k = -1; k <= 1; ++k) {
        painter.drawLine(QPointF(-r + (k + 1) * r * 0.66, r), QPointF(-r + (k + 1) * r * 0.66 + r * 0.66, -r));
    }
    painter.restore();
    painter.setBrush(Qt::NoBrush);
}

} // namespace prehensile::widgets
