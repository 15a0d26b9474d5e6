#pragma once

#include "canvas/overlays/CanvasOverlay.h"

namespace prehensile::widgets {

class GraspDocument;

/// The unbalanced wrench on the object while the forces do not balance: -G^fs, eq. (33). G^fs is
/// the gradient of the energy dU/deps_o, so the object would move along -G^fs: under a weight the
/// contacts do not carry, the arrow points down with the weight, not up against it. The force is an
/// arrow from the object frame origin and the moment an arc about it; lengths grow with the
/// residual relative to the sum of the normal forces, so a small imbalance is visible and a large
/// one stays on screen. The legend beside the arrow says what it is, with the values rounded to
/// what the analysis resolves (AnalysisFormat::measured).
class WrenchOverlay : public CanvasOverlay {
    Q_OBJECT
public:
    explicit WrenchOverlay(GraspDocument* document, QObject* parent = nullptr);

    void paint(QPainter& painter, const CanvasState& state) const override;
    /// The legend drawn beside the arrow (empty when nothing is drawn).
    QString legend() const;

private:
    GraspDocument* document_;
};

} // namespace prehensile::widgets
