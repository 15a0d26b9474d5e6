#include "canvas/overlays/LayoutOverlay.h"

#include "canvas/SpriteCache.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "geometry/Kinematics.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace prehensile::widgets {

namespace {

QColor severityColour(FindingSeverity s)
{
    switch (s) {
    case FindingSeverity::Error:
        return QColor(0xe0, 0x24, 0x24);
    case FindingSeverity::Warning:
        return QColor(0xe8, 0x8a, 0x00);
    case FindingSeverity::Info:
        break;
    }
    return QColor(0x6b, 0x72, 0x80);
}

Eigen::Vector2d origin(const Transform2& t)
{
    return t.topRightCorner<2, 1>();
}

/// The body of a link as a wide rounded line, in pixels.
void paintLinkBody(QPainter& painter, const ViewTransform& view, const Grasp& grasp, const FingerFrames& frames,
                   int finger, int joint, const QColor& colour, bool emphasised)
{
    const Joint& j = grasp.fingers[finger].joints[joint];
    const Transform2& f = frames.joints[joint];
    const Eigen::Vector2d a = origin(f);
    const Eigen::Vector2d b = a + f.topLeftCorner<2, 1>() * j.link.length;
    const double width = std::max(view.toPxLength(j.link.thickness), 6.0) + (emphasised ? 6.0 : 2.0);
    QColor fill = colour;
    fill.setAlpha(emphasised ? 170 : 120);
    // A filled rounded box along the link: the shape of a wide round-capped line, without the
    // cost of stroking one on every drag move.
    const QPointF pa = view.toPx(a);
    const QPointF d = view.toPx(b) - pa;
    const double length = std::hypot(d.x(), d.y());
    if (!std::isfinite(length)) {
        return;
    }
    const double r = 0.5 * width;
    painter.save();
    painter.translate(pa);
    painter.rotate(std::atan2(d.y(), d.x()) * 180.0 / M_PI);
    painter.setPen(Qt::NoPen);
    painter.setBrush(fill);
    painter.drawRoundedRect(QRectF(-r, -r, length + width, width), r, r);
    painter.restore();
}

} // namespace

LayoutOverlay::LayoutOverlay(GraspDocument* document, LayoutChecker* checker, QObject* parent)
    : CanvasOverlay(parent), document_(document), checker_(checker)
{
    connect(checker_, &LayoutChecker::findingsChanged, this, &CanvasOverlay::changed);
    connect(checker_, &LayoutChecker::focusChanged, this, &CanvasOverlay::changed);
}

void LayoutOverlay::paint(QPainter& painter, const CanvasState& state) const
{
    const auto& findings = checker_->findings();
    if (findings.empty()) {
        return;
    }
    const Grasp& g = document_->grasp();
    std::vector<FingerFrames> frames;
    frames.reserve(g.fingers.size());
    for (const Finger& f : g.fingers) {
        frames.push_back(fingerFrames(f));
    }
    const ViewTransform& view = state.view;
    painter.save();
    // The parts of the first findings (errors come first) and of the focused one are filled, and
    // the first 256 get a marker; past that nothing is drawn, so that a thousand findings (a grasp
    // at the file limits) keep a repaint within a drag's frame. The Checks list has them all.
    constexpr std::size_t maxHighlighted = 64;
    constexpr std::size_t maxMarked = 256;
    for (std::size_t i = 0; i < findings.size(); ++i) {
        const LayoutFinding& finding = findings[i];
        if (finding.severity == FindingSeverity::Info) {
            continue;
        }
        const bool emphasised = static_cast<int>(i) == checker_->focusedFinding();
        const bool highlighted = emphasised || i < maxHighlighted;
        if (!emphasised && i >= maxMarked) {
            continue;
        }
        const QColor colour = severityColour(finding.severity);
        for (const LayoutPart& part : highlighted ? finding.parts : std::vector<LayoutPart>{}) {
            const bool fingerOk = part.finger >= 0 && part.finger < static_cast<int>(g.fingers.size());
            if (part.kind == LayoutPart::Kind::Link && fingerOk && part.joint >= 0 &&
                part.joint < static_cast<int>(g.fingers[part.finger].joints.size())) {
                paintLinkBody(painter, view, g, frames[part.finger], part.finger, part.joint, colour, emphasised);
            } else if (part.kind == LayoutPart::Kind::Palm && fingerOk) {
                const Finger& f = g.fingers[part.finger];
                const double t = f.joints.empty() ? 0.004 : f.joints.front().link.thickness;
                QColor fill = colour;
                fill.setAlpha(emphasised ? 170 : 110);
                painter.setPen(Qt::NoPen);
                painter.setBrush(fill);
                const double r = std::max(view.toPxLength(t / 2.0), 5.0) + 2.0;
                painter.drawEllipse(view.toPx(origin(frames[part.finger].base)), r, r);
                painter.setBrush(Qt::NoBrush);
            } else if (part.kind == LayoutPart::Kind::Contact && fingerOk) {
                const FingerFrames& fr = frames[part.finger];
                Transform2 t;
                if (part.joint < 0 && part.contact >= 0 && part.contact < static_cast<int>(fr.baseContacts.size())) {
                    t = fr.baseContacts[part.contact];
                } else if (part.joint >= 0 && part.joint < static_cast<int>(fr.linkContacts.size()) &&
                           part.contact >= 0 && part.contact < static_cast<int>(fr.linkContacts[part.joint].size())) {
                    t = fr.linkContacts[part.joint][part.contact];
                } else {
                    continue;
                }
                painter.setPen(QPen(colour, emphasised ? 3.0 : 2.0));
                painter.drawEllipse(view.toPx(origin(t)), 9.0, 9.0);
            }
        }
        // The marker at the place of the finding: a ring with an exclamation mark.
        SpriteCache::drawWarningMarker(painter, view.toPx(finding.place), emphasised ? 9.0 : 7.0, colour);
    }
    painter.restore();
}

QString LayoutOverlay::toolTipAt(const QPointF& px, const CanvasState& state) const
{
    QStringList lines;
    for (const LayoutFinding& f : checker_->findings()) {
        if (f.severity == FindingSeverity::Info) {
            continue;
        }
        const QPointF d = state.view.toPx(f.place) - px;
        if (std::hypot(d.x(), d.y()) <= 10.0) {
            lines << QStringLiteral("<b>%1</b>: %2")
                         .arg(QString::fromUtf8(severityName(f.severity)),
                              QString::fromStdString(f.message).toHtmlEscaped());
        }
    }
    return lines.join(QStringLiteral("<br>"));
}

} // namespace prehensile::widgets
