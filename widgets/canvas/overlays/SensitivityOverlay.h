#pragma once

#include "canvas/overlays/CanvasOverlay.h"
#include "mechanics/Analysis.h"

#include <Eigen/Core>
#include <QRectF>
#include <array>
#include <vector>

namespace prehensile::widgets {

class GraspDocument;

/// The families of sensitivity arrows that can be shown or hidden.
enum class SensitivityFamily { ObjectCurvature, FingerCurvature, SurfaceStiffness, JointStiffness };

SensitivityFamily familyOf(ParameterKind kind);

/// Sensitivity arrows, eqs. (34)-(38): dH^fs/dp = c b b^T for each parameter p. At each contact the
/// curvature effects b_o, b_f and the surface-stiffness effects b_sp(x, y, zeta), at each joint
/// b_sa: the translation part of b as an arrow, its rotation part as an arc, each scaled to the
/// largest of its family. The colour says how p moves the weakest eigenvalue: blue raises it, red
/// lowers it, stronger the larger |d lambda_min / dp| within the family. Hovering an arrow shows
/// the values.
class SensitivityOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    explicit SensitivityOverlay(GraspDocument* document, QObject* parent = nullptr);

    bool familyShown(SensitivityFamily family) const { return shownFamilies_[static_cast<int>(family)]; }
    void setFamilyShown(SensitivityFamily family, bool shown);

    /// One arrow as drawn: where it starts (model, base frame), its ends in pixels at the last
    /// paint, and the sensitivity it shows.
    struct Arrow {
        int sensitivity = 0;
        Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
        Eigen::Vector2d translation = Eigen::Vector2d::Zero(); ///< b_x, b_y in the base frame, normalised to its family
        double rotation = 0.0;                                 ///< b_zeta normalised to its family
        double relativeEffect = 0.0;                           ///< |d lambda_min / dp| / family max
        double rank = 0.0; ///< |(p / lambda_1) d lambda_1 / dp|: which arrows are drawn, and labelled first
    };
    /// The arrows of the families shown (rebuilt when the analysis changes).
    const std::vector<Arrow>& arrows() const { return arrows_; }

    void paint(QPainter& painter, const CanvasState& state) const override;
    QString toolTipAt(const QPointF& px, const CanvasState& state) const override;

    /// The longest arrow is this fraction of the grasp's size (the extent of the contacts, the
    /// joints and the object frame), and at most maxArrowPx; the shortest is minArrowFraction of it.
    static constexpr double maxArrowFraction = 0.3;
    static constexpr double minArrowFraction = 0.25;
    static constexpr double maxArrowPx = 70.0;

    /// The grasp's size the arrows are drawn in proportion to, m.
    double graspSize() const { return graspSize_; }
    /// Where arrow i's tip is drawn at `state`, in pixels.
    QPointF tipPx(const Arrow& a, const CanvasState& state) const;
    /// The box of each arrow's letter at `state`, in arrow order; a null box when the letter could
    /// not be placed clear of the others. No two boxes intersect.
    std::vector<QRectF> labelBoxes(const CanvasState& state) const;

private:
    void rebuild();
    double longestArrowPx(const CanvasState& state) const;

    GraspDocument* document_;
    std::array<bool, 4> shownFamilies_{true, true, true, true};
    std::vector<Arrow> arrows_;
    double graspSize_ = 0.01;
};

} // namespace prehensile::widgets
