#include "window/NewHandPreview.h"

#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "geometry/PlacedContacts.h"

#include <QPainter>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <algorithm>

namespace prehensile::widgets {

NewHandPreview::NewHandPreview(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(240, 240);
    setAccessibleName(tr("Preview of the new hand"));
}

void NewHandPreview::setGrasp(const std::optional<Grasp>& grasp)
{
    grasp_ = grasp;
    update();
}

void NewHandPreview::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    if (!grasp_) {
        p.setPen(palette().text().color());
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("No hand to show"));
        return;
    }
    const Grasp& g = *grasp_;
    // In mm, y up; fitted about the extent of the palm, the bases and the object.
    double extent = 1.0;
    const auto grow = [&extent](double x, double y) { extent = std::max({extent, std::abs(x), std::abs(y)}); };
    if (g.palm) {
        for (const Eigen::Vector2d& q : g.palm->points) {
            grow(1000.0 * q.x() + 500.0 * g.palm->thickness, 1000.0 * q.y() + 500.0 * g.palm->thickness);
        }
    }
    for (const Finger& f : g.fingers) {
        grow(1000.0 * f.base.x, 1000.0 * f.base.y);
    }
    const ObjectOutline outline(g);
    if (!outline.empty()) {
        grow(1000.0 * (outline.boundingRadius() + std::abs(g.objectPose.x)),
             1000.0 * (outline.boundingRadius() + std::abs(g.objectPose.y)));
    }
    const double scale = 0.46 * std::min(width(), height()) / extent;
    p.translate(width() / 2.0, height() / 2.0);
    p.scale(scale, -scale);
    const QColor ink = palette().text().color();
    if (g.palm) {
        QPolygonF line;
        for (const Eigen::Vector2d& q : g.palm->points) {
            line << QPointF(1000.0 * q.x(), 1000.0 * q.y());
        }
        QPainterPath mid;
        mid.addPolygon(line);
        if (g.palm->closed) {
            mid.closeSubpath();
        }
        QPainterPathStroker stroker;
        stroker.setWidth(1000.0 * g.palm->thickness);
        stroker.setCapStyle(Qt::RoundCap);
        stroker.setJoinStyle(Qt::RoundJoin);
        p.setPen(QPen(ink, 0.0));
        p.setBrush(palette().mid());
        p.drawPath(stroker.createStroke(mid).simplified());
    }
    if (!outline.empty()) {
        QPolygonF object;
        for (const Eigen::Vector2d& q : outline.tessellate(1e-5)) {
            object << QPointF(1000.0 * q.x(), 1000.0 * q.y());
        }
        p.setPen(QPen(ink, 0.0));
        p.setBrush(palette().alternateBase());
        p.drawPolygon(object);
    }
    p.setBrush(palette().button());
    for (const Finger& f : g.fingers) {
        const FingerFrames frames = fingerFrames(f);
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            const Link& link = f.joints[j].link;
            const Transform2& t = frames.joints[j];
            const double h = 0.5 * link.thickness;
            QPolygonF box;
            for (const Eigen::Vector2d& c : {Eigen::Vector2d(0.0, -h), Eigen::Vector2d(link.length, -h),
                                             Eigen::Vector2d(link.length, h), Eigen::Vector2d(0.0, h)}) {
                const Eigen::Vector2d q = t.topLeftCorner<2, 2>() * c + t.topRightCorner<2, 1>();
                box << QPointF(1000.0 * q.x(), 1000.0 * q.y());
            }
            p.drawPolygon(box);
            // The link's profile segments (a template's rounded pads and ends), as the canvas
            // draws them: each segment's body, from its surface to its root line.
            for (const ProfileSegment& segment : link.profile) {
                QPolygonF body;
                for (const Eigen::Vector2d& c : segmentSurface(segment).bodyOutline(12)) {
                    const Eigen::Vector2d q = t.topLeftCorner<2, 2>() * c + t.topRightCorner<2, 1>();
                    body << QPointF(1000.0 * q.x(), 1000.0 * q.y());
                }
                p.drawPolygon(body);
            }
        }
    }
    p.setPen(Qt::NoPen);
    p.setBrush(palette().highlight());
    const double dot = 3.0 / scale;
    for (const PlacedContact& pc : placedContacts(g)) {
        const Eigen::Vector2d q = pc.point();
        p.drawEllipse(QPointF(1000.0 * q.x(), 1000.0 * q.y()), dot, dot);
    }
}

} // namespace prehensile::widgets
