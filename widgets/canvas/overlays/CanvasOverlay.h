#pragma once

#include "canvas/CanvasState.h"

#include <QObject>
#include <QPointF>
#include <QString>

class QPainter;

namespace prehensile::widgets {

/// A layer drawn over the grasp on the canvas (layout findings, residual wrench, sensitivity
/// arrows, the animated mode). Overlays only draw what the document and the core computed; they
/// emit changed() when they need a repaint. The canvas owns them and paints them in the order
/// they were added.
class CanvasOverlay : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// Whether the canvas shows the overlay at all.
    bool isShown() const { return shown_; }
    void setShown(bool shown)
    {
        if (shown != shown_) {
            shown_ = shown;
            emit changed();
        }
    }

    virtual void paint(QPainter& painter, const CanvasState& state) const = 0;
    /// Rich text describing what is under the pixel position, or empty.
    virtual QString toolTipAt(const QPointF& px, const CanvasState& state) const
    {
        Q_UNUSED(px);
        Q_UNUSED(state);
        return {};
    }

signals:
    void changed();

private:
    bool shown_ = true;
};

} // namespace prehensile::widgets
