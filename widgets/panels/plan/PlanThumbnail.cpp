#include "panels/plan/PlanThumbnail.h"

#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "geometry/PlacedContacts.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <vector>

namespace prehensile::widgets {

QPixmap planThumbnail(const Grasp& grasp, int size, const QColor& ink, const QColor& fill, const QColor& contact)
{
    std::vector<Eigen::Vector2d> outline;
    if (grasp.objectShape.kind != OutlineKind::None) {
        outline = ObjectOutline(grasp.objectShape, grasp.objectPose).tessellate(1e-4);
    }
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> links;
    for (const Finger& f : grasp.fingers) {
        const FingerFrames frames = fingerFrames(f);
        for (std::size_t j = 0; j < f.joints.size() && j < frames.joints.size(); ++j) {
            const Transform2& t = frames.joints[j];
            const Eigen::Vector2d a = t.topRightCorner<2, 1>();
            links.emplace_back(a, a + t.topLeftCorner<2, 1>() * f.joints[j].link.length);
        }
    }
    Eigen::Vector2d lo(1e300, 1e300);
    Eigen::Vector2d hi(-1e300, -1e300);
    const auto grow = [&](const Eigen::Vector2d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    std::for_each(outline.begin(), outline.end(), grow);
    for (const auto& [a, b] : links) {
        grow(a);
        grow(b);
    }
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    if (!(lo.x() <= hi.x())) {
        return pixmap;
    }
    const double margin = 6.0;
    const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-6});
    const double scale = (size - 2.0 * margin) / extent;
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    const auto px = [&](const Eigen::Vector2d& p) {
        return QPointF(0.5 * size + (p.x() - centre.x()) * scale, 0.5 * size - (p.y() - centre.y()) * scale);
    };
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing, true);
    if (!outline.empty()) {
        QPainterPath path;
        for (std::size_t i = 0; i < outline.size(); ++i) {
            i == 0 ? path.moveTo(px(outline[i])) : path.lineTo(px(outline[i]));
        }
        path.closeSubpath();
        painter.setPen(QPen(ink, 1.0));
        painter.setBrush(fill);
        painter.drawPath(path);
    }
    painter.setPen(QPen(ink, 2.5, Qt::SolidLine, Qt::RoundCap));
    for (const auto& [a, b] : links) {
        painter.drawLine(px(a), px(b));
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(contact);
    for (const PlacedContact& c : placedContacts(grasp)) {
        painter.drawEllipse(px(c.point()), 2.5, 2.5);
    }
    return pixmap;
}

} // namespace prehensile::widgets
