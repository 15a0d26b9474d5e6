#pragma once

#include "canvas/CanvasState.h"
#include "canvas/ContactItem.h"
#include "canvas/FingerItem.h"
#include "canvas/GridItem.h"
#include "canvas/ObjectItem.h"
#include "canvas/PalmItem.h"
#include "canvas/overlays/CanvasOverlay.h"
#include "canvas/tools/DragTool.h"
#include "canvas/tools/SelectTool.h"

#include <QPixmap>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

namespace prehensile::widgets {

class GraspDocument;
class LayoutChecker;
class VerdictModel;

/// The 2D view of the grasp. Thin items mirror the model (syncWithModel on every change); the
/// SelectTool and the drag tools turn mouse and keys into undoable commands. Wheel zooms about
/// the cursor; the middle button, or Space + left button, pans.
class GraspCanvas : public QWidget {
    Q_OBJECT
public:
    explicit GraspCanvas(GraspDocument* document, QWidget* parent = nullptr);
    ~GraspCanvas() override;

    void setDark(bool dark);
    const ViewTransform& view() const { return state_.view; }
    /// Shows the model at `view` (scale and origin), as a zoom or pan by the user does.
    void setView(const ViewTransform& view);
    /// Pixel position of a model point (tests use it to aim the mouse).
    QPointF toPx(const Eigen::Vector2d& model) const { return state_.view.toPx(model); }
    GraspRef hovered() const { return state_.hover; }
    bool dragging() const { return drag_ != nullptr; }
    const std::vector<FingerItem>& fingerItems() const { return fingers_; }
    /// What a press at `px` would grab (with Shift held: link ends too).
    GraspRef pickAt(const QPointF& px, bool shift) const;
    /// Where to press to grab `ref`, in pixels: a finger base, a contact, a link end, an outline
    /// handle, the object frame, or the point a fraction `along` down a link. Empty when the
    /// canvas shows no such part.
    std::optional<QPointF> grabPoint(const GraspRef& ref, double along = 0.5) const;
    /// Adds a layer drawn over the grasp (in the order added); the canvas repaints when it changes.
    CanvasOverlay* addOverlay(std::unique_ptr<CanvasOverlay> overlay);
    /// The status badge counts the layout: a layout error is shown before the verdict.
    void setLayoutChecker(LayoutChecker* checker);
    /// The verdict model the badge shows (the one the window's views share); until one is given,
    /// the canvas's own.
    void setVerdictModel(VerdictModel* model);
    /// The text of the status badge (tests read it).
    QString badgeText() const;

public slots:
    void fitToView();
    void zoomIn();
    void zoomOut();

signals:
    void cursorMoved(double xMm, double yMm);
    void zoomChanged(double pxPerMm);
    /// Right click: the target under the mouse is selected first.
    void contextMenuRequested(const QPoint& globalPos);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    bool focusNextPrevChild(bool next) override;

private:
    void syncWithModel();
    void zoomAt(const QPointF& px, double factor);
    void updateHover(const QPointF& px, Qt::KeyboardModifiers modifiers);
    CanvasMouse mouseAt(const QPointF& px, Qt::KeyboardModifiers modifiers) const;
    void paintStatusBadge(QPainter& painter);
    VerdictModel* verdict_ = nullptr;

    GraspDocument* document_;
    CanvasState state_;
    GridItem grid_;
    PalmItem palm_;
    ObjectItem object_;
    std::vector<FingerItem> fingers_;
    std::vector<ContactItem> contacts_;
    double metresPerNewton_ = 0.0;
    SelectTool select_;
    std::unique_ptr<DragTool> drag_;
    bool panning_ = false;
    bool spaceHeld_ = false;
    bool toolTipShown_ = false; ///< a hover tooltip of this canvas is up
    bool autoFit_ = true;       ///< fit on every resize until the user zooms or pans
    QPointF lastPanPx_;
    QPixmap gridCache_;
    double gridCacheScale_ = 0.0;
    QPointF gridCacheOrigin_;
    QColor gridCacheBackground_;
    bool staticLayerValid_ = false;
    /// The fingers the last change moved (1) and those it left (0): a drag repaints the fingers
    /// it moves over a layer holding the grid, the outline, the palm and every other finger.
    std::vector<char> moving_;
    std::vector<std::size_t> contactStart_; ///< contacts_ of finger i: [contactStart_[i], contactStart_[i + 1])
    struct FingerLayerKey {
        std::vector<char> moving;
        GraspRef hover;
        GraspRef selection;
        bool shiftHeld = false;
        bool detailed = true;
        friend bool operator==(const FingerLayerKey&, const FingerLayerKey&) = default;
    };
    QPixmap fingerLayer_;
    FingerLayerKey fingerLayerKey_;
    bool fingerLayerValid_ = false;
    std::vector<double> staticKey_;
    ObjectShape shownShape_;
    std::vector<std::unique_ptr<CanvasOverlay>> overlays_;
};

} // namespace prehensile::widgets
