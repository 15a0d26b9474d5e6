#pragma once

#include "canvas/CanvasState.h"
#include "geometry/Kinematics.h"
#include "model/Finger.h"

#include <Eigen/Core>
#include <vector>

class QPainter;

namespace prehensile::widgets {

/// A thin mirror of one finger for drawing and picking: the base, the links as bodies of their
/// thickness and the joints (revolute: a circle; prismatic: a slider on its rail).
class FingerItem {
public:
    struct LinkShape {
        JointType type = JointType::Revolute;
        Eigen::Vector2d start = Eigen::Vector2d::Zero();     ///< joint frame origin
        Eigen::Vector2d end = Eigen::Vector2d::Zero();       ///< end of the link (next joint)
        Eigen::Vector2d axis = Eigen::Vector2d::UnitX();     ///< link direction (joint frame x)
        Eigen::Vector2d railStart = Eigen::Vector2d::Zero(); ///< prismatic: position at q = 0
        double thickness = 0.0;
        /// The pads of its contacts (PadSurface::bodyOutline), base frame: drawn on the box.
        std::vector<std::vector<Eigen::Vector2d>> pads;
        /// Per pad: its surface is rigid along some axis (Contact::rigid), drawn solid, not as a spring.
        std::vector<bool> rigidPads;

        friend bool operator==(const LinkShape&, const LinkShape&) = default;
    };

    void syncWithModel(const Finger& finger, int index);
    void paint(QPainter& painter, const CanvasState& state) const;
    /// Whether `other` paints exactly as this does (the canvas keeps unchanged fingers in a layer).
    bool drawnAlike(const FingerItem& other) const
    {
        return index_ == other.index_ && base_ == other.base_ && baseAxis_ == other.baseAxis_ && links_ == other.links_;
    }

    int index() const { return index_; }
    const FingerFrames& frames() const { return frames_; }
    const std::vector<LinkShape>& links() const { return links_; }
    Eigen::Vector2d basePoint() const { return base_; }
    /// Radius of the base handle, px.
    static constexpr double baseHandleRadius = 7.0;
    /// Width of a link body on screen, px: its thickness, but never thinner than this.
    static double linkWidthPx(const LinkShape& link, const ViewTransform& view);

private:
    void paintLink(QPainter& painter, const CanvasState& state, int joint) const;
    void paintJoint(QPainter& painter, const CanvasState& state, int joint) const;
    void paintBase(QPainter& painter, const CanvasState& state) const;

    int index_ = 0;
    FingerFrames frames_;
    std::vector<LinkShape> links_;
    Eigen::Vector2d base_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d baseAxis_ = Eigen::Vector2d::UnitX();
};

} // namespace prehensile::widgets
