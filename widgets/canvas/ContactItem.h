#pragma once

#include "canvas/CanvasState.h"
#include "geometry/Transform2.h"
#include "model/Contact.h"

#include <Eigen/Core>

class QPainter;

namespace prehensile::widgets {

/// A thin mirror of one contact: the point on the link surface, its normal, the normal force as
/// an arrow scaled to the force, and the local geometry: the link-surface arc of curvature
/// kappa_f and the object arc of kappa_o. A rolling contact carries a small wheel on the link
/// side, a sticking one a hatched pad, and either its tangential force as a second arrow.
class ContactItem {
public:
    void syncWithModel(const Contact& contact, const Transform2& frame, const GraspRef& ref);
    /// detailed: with the surface arcs and the normal (off when hundreds of contacts are shown).
    void paint(QPainter& painter, const CanvasState& state, double metresPerNewton, bool detailed = true) const;

    const GraspRef& ref() const { return ref_; }
    Eigen::Vector2d point() const { return point_; }
    Eigen::Vector2d normal() const { return normal_; }
    double normalForce() const { return force_; }
    ContactModel model() const { return model_; }
    static constexpr double handleRadius = 4.5; ///< px
    /// Equal items paint alike (the canvas keeps unchanged contacts in a layer).
    friend bool operator==(const ContactItem&, const ContactItem&) = default;

private:
    GraspRef ref_;
    Eigen::Vector2d point_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal_ = Eigen::Vector2d::UnitX();
    Eigen::Vector2d tangent_ = Eigen::Vector2d::UnitY();
    double kappaFinger_ = 0.0;
    double kappaObject_ = 0.0;
    double force_ = 0.0;
    double tangentialForce_ = 0.0;
    ContactModel model_ = ContactModel::Sliding;
};

} // namespace prehensile::widgets
