#include "canvas/GraspCanvas.h"

#include "canvas/CanvasPicker.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "document/Units.h"
#include "mechanics/Actuation.h"
#include "presentation/AnalysisFormat.h"
#include "presentation/VerdictModel.h"

#include <Eigen/Geometry>
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

GraspCanvas::GraspCanvas(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), select_(document)
{
    state_.palette = CanvasPalette::light();
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(320, 240);
    connect(document_, &GraspDocument::graspChanged, this, &GraspCanvas::syncWithModel);
    // A hover tooltip is about the grasp it was shown over (a contact's sensitivities, a
    // finding): a change (the contact deleted) takes it away; the next mouse move shows the new.
    connect(document_, &GraspDocument::graspChanged, this, [this] {
        if (toolTipShown_) {
            QToolTip::hideText();
            toolTipShown_ = false;
        }
    });
    connect(document_, &GraspDocument::analysisChanged, this, qOverload<>(&QWidget::update));
    setVerdictModel(new VerdictModel(document_, this));
    connect(document_, &GraspDocument::selectionChanged, this, [this] {
        state_.selection = document_->selection();
        update();
    });
    connect(document_, &GraspDocument::fileChanged, this, [this] {
        drag_.reset();
        autoFit_ = true; // a new file is shown whole, and stays fitted until the user zooms or pans
        fitToView();
    });
    syncWithModel();
}

GraspCanvas::~GraspCanvas() = default;

CanvasOverlay* GraspCanvas::addOverlay(std::unique_ptr<CanvasOverlay> overlay)
{
    CanvasOverlay* o = overlay.get();
    connect(o, &CanvasOverlay::changed, this, qOverload<>(&QWidget::update));
    overlays_.push_back(std::move(overlay));
    update();
    return o;
}

void GraspCanvas::setDark(bool dark)
{
    state_.palette = dark ? CanvasPalette::dark() : CanvasPalette::light();
    staticLayerValid_ = false;
    update();
}

void GraspCanvas::syncWithModel()
{
    // An actuated finger's forces are computed on every read, drawn as they are (an ejected one negative).
    std::optional<Grasp> computed;
    const Grasp& g = graspWithActualForces(document_->grasp(), computed);
    // The grid, palm and outline are kept in a pixmap: redraw it only when they move.
    std::vector<double> staticKey{g.objectPose.x, g.objectPose.y, g.objectPose.theta};
    for (const Finger& f : g.fingers) {
        staticKey.insert(staticKey.end(), {f.base.x, f.base.y, f.base.theta});
        for (const Joint& j : f.joints) {
            staticKey.push_back(j.link.thickness);
        }
    }
    if (staticKey != staticKey_ || !(g.objectShape == shownShape_)) {
        staticKey_ = std::move(staticKey);
        shownShape_ = g.objectShape;
        palm_.syncWithModel(g);
        object_.syncWithModel(g);
        staticLayerValid_ = false;
    }
    object_.syncLoads(g);
    // Kept to tell which fingers this change moved.
    const std::vector<FingerItem> fingersBefore = fingers_;
    const std::vector<ContactItem> contactsBefore = std::move(contacts_);
    const std::vector<std::size_t> startsBefore = std::move(contactStart_);
    const double metresPerNewtonBefore = metresPerNewton_;
    fingers_.resize(g.fingers.size());
    contacts_.clear();
    contactStart_.assign(1, 0);
    double maxForce = 0.0;
    Eigen::AlignedBox2d box(Eigen::Vector2d::Zero());
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        const int fi = static_cast<int>(i);
        FingerItem& item = fingers_[i];
        item.syncWithModel(g.fingers[i], fi);
        box.extend(item.basePoint());
        for (const FingerItem::LinkShape& l : item.links()) {
            box.extend(l.end);
        }
        const FingerFrames& frames = item.frames();
        const Finger& f = g.fingers[i];
        for (std::size_t k = 0; k < f.baseContacts.size(); ++k) {
            contacts_.emplace_back();
            contacts_.back().syncWithModel(f.baseContacts[k], frames.baseContacts[k],
                                           GraspRef::contactRef(fi, -1, static_cast<int>(k)));
            maxForce = std::max(maxForce, std::abs(f.baseContacts[k].normalForce));
        }
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            const auto& list = f.joints[j].link.contacts;
            for (std::size_t k = 0; k < list.size(); ++k) {
                contacts_.emplace_back();
                contacts_.back().syncWithModel(list[k], frames.linkContacts[j][k],
                                               GraspRef::contactRef(fi, static_cast<int>(j), static_cast<int>(k)));
                maxForce = std::max(maxForce, std::abs(list[k].normalForce));
            }
        }
        contactStart_.push_back(contacts_.size());
    }
    // The weight and the external force share the contact forces' scale.
    maxForce = std::max({maxForce, object_.weight().norm(), object_.externalForce().norm()});
    // Force arrows: the largest force is drawn at 10 to 25 % of the hand's size, on a scale of
    // 1, 2 or 5 x 10^k m/N. A round scale reads well ("1 N = 20 mm"), and a drag that changes the
    // hand's size a little leaves the arrows, and the fingers not dragged, as they were.
    const double extent = std::max(box.diagonal().norm(), 0.01);
    // A hand 1e300 m across has an infinite diagonal: no scale then, rather than infinite arrows.
    const double scale = 0.25 * extent / maxForce;
    metresPerNewton_ = maxForce > 0.0 && std::isfinite(scale) && scale > 0.0 ? GridItem::niceAtMost(scale) : 0.0;
    state_.metresPerNewton = metresPerNewton_; // the overlays draw contacts on the same scale

    // Which fingers moved: all when the count or the force scale changed. A change that moved
    // none (a selection, the outline) keeps the last set, so the layer is not rebuilt for it.
    std::vector<char> moved(fingers_.size(), 1);
    if (fingersBefore.size() == fingers_.size() && metresPerNewtonBefore == metresPerNewton_) {
        for (std::size_t i = 0; i < fingers_.size(); ++i) {
            const auto was = contactsBefore.begin();
            const auto now = contacts_.begin();
            moved[i] = !(fingers_[i].drawnAlike(fingersBefore[i]) &&
                         std::equal(now + static_cast<std::ptrdiff_t>(contactStart_[i]),
                                    now + static_cast<std::ptrdiff_t>(contactStart_[i + 1]),
                                    was + static_cast<std::ptrdiff_t>(startsBefore[i]),
                                    was + static_cast<std::ptrdiff_t>(startsBefore[i + 1])));
        }
    }
    if (moving_.size() != moved.size() || std::find(moved.begin(), moved.end(), 1) != moved.end()) {
        moving_ = std::move(moved);
    }
    state_.selection = document_->selection();
    if (!document_->isValidRef(state_.hover)) {
        state_.hover = {};
    }
    update();
}

// ---- view --------------------------------------------------------------------------------

void GraspCanvas::fitToView()
{
    Eigen::AlignedBox2d box(Eigen::Vector2d::Zero());
    for (const FingerItem& f : fingers_) {
        box.extend(f.basePoint());
        for (const FingerItem::LinkShape& l : f.links()) {
            box.extend(l.start - Eigen::Vector2d::Constant(l.thickness));
            box.extend(l.end + Eigen::Vector2d::Constant(l.thickness));
            box.extend(l.end - Eigen::Vector2d::Constant(l.thickness));
            box.extend(l.railStart);
        }
    }
    for (const ContactItem& c : contacts_) {
        box.extend(c.point() + c.normal() * c.normalForce() * metresPerNewton_);
    }
    box.extend(object_.origin());
    if (object_.hasOutline()) {
        const QRectF r = object_.outline().boundingRect();
        box.extend(Eigen::Vector2d(r.left(), r.top()));
        box.extend(Eigen::Vector2d(r.right(), r.bottom()));
    }
    const Eigen::Vector2d size = box.sizes().cwiseMax(Eigen::Vector2d::Constant(0.005));
    const double margin = 60.0;
    const double sx = std::max(width() - 2.0 * margin, 50.0) / size.x();
    const double sy = std::max(height() - 2.0 * margin, 50.0) / size.y();
    state_.view.scale = std::min(sx, sy);
    const Eigen::Vector2d c = box.center();
    state_.view.origin = QPointF(width() / 2.0 - c.x() * state_.view.scale, height() / 2.0 + c.y() * state_.view.scale);
    autoFit_ = true; // and stays so through resizes until the user zooms or pans
    emit zoomChanged(state_.view.scale / mmPerMetre);
    update();
}

void GraspCanvas::zoomAt(const QPointF& px, double factor)
{
    autoFit_ = false;
    const Eigen::Vector2d anchor = state_.view.toModel(px);
    state_.view.scale = std::clamp(state_.view.scale * factor, 50.0, 5.0e7);
    const QPointF moved = state_.view.toPx(anchor);
    state_.view.origin += px - moved;
    emit zoomChanged(state_.view.scale / mmPerMetre);
    update();
}

void GraspCanvas::setView(const ViewTransform& view)
{
    autoFit_ = false;
    state_.view = view;
    emit zoomChanged(state_.view.scale / mmPerMetre);
    update();
}

void GraspCanvas::zoomIn()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.25);
}

void GraspCanvas::zoomOut()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / 1.25);
}

void GraspCanvas::resizeEvent(QResizeEvent*)
{
    // Until the user zooms or pans, the view follows the canvas's size: the window's first
    // layout, a restored geometry or a maximised window each resize it after the first fit.
    if (autoFit_) {
        fitToView();
    }
}

// ---- painting ----------------------------------------------------------------------------

void GraspCanvas::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    const QRectF area = rect();
    // The grid only changes with the view: keep it in a pixmap between frames.
    const qreal dpr = devicePixelRatioF();
    const bool gridValid = staticLayerValid_ && gridCache_.size() == size() * dpr &&
                           gridCacheScale_ == state_.view.scale && gridCacheOrigin_ == state_.view.origin &&
                           gridCacheBackground_ == state_.palette.background;
    if (!gridValid) {
        gridCache_ = QPixmap(size() * dpr);
        gridCache_.setDevicePixelRatio(dpr);
        gridCache_.fill(state_.palette.background);
        QPainter gp(&gridCache_);
        gp.setRenderHint(QPainter::Antialiasing);
        gp.setRenderHint(QPainter::TextAntialiasing);
        gp.setFont(font());
        grid_.paint(gp, state_, area);
        object_.paintOutline(gp, state_);
        palm_.paint(gp, state_);
        staticLayerValid_ = true;
        gridCacheScale_ = state_.view.scale;
        gridCacheOrigin_ = state_.view.origin;
        gridCacheBackground_ = state_.palette.background;
    }
    // Level of detail: with more than 256 contacts on the screen their surface arcs and normals
    // are an unreadable thicket that costs most of a repaint (a grasp at the file limits has
    // 1,408); the dots and force arrows stay, and zooming in brings the arcs back.
    constexpr int maxDetailedContacts = 256;
    const QRectF screen = rect();
    const int onScreen = static_cast<int>(std::count_if(contacts_.begin(), contacts_.end(), [&](const ContactItem& c) {
        return screen.contains(state_.view.toPx(c.point()));
    }));
    const bool detailed = onScreen <= maxDetailedContacts;
    // The fingers the last change did not move, with their contacts, are kept in a second layer
    // over the grid: a drag of one finger of five repaints one. The moved fingers are drawn over
    // the others' contacts, which puts what is being dragged on top.
    const auto paintFingers = [&](QPainter& p, char which) {
        for (std::size_t i = 0; i < fingers_.size(); ++i) {
            if (moving_[i] == which) {
                fingers_[i].paint(p, state_);
            }
        }
        for (std::size_t i = 0; i < fingers_.size(); ++i) {
            if (moving_[i] == which) {
                for (std::size_t k = contactStart_[i]; k < contactStart_[i + 1]; ++k) {
                    contacts_[k].paint(p, state_, metresPerNewton_, detailed);
                }
            }
        }
    };
    if (std::find(moving_.begin(), moving_.end(), 0) == moving_.end()) {
        painter.drawPixmap(0, 0, gridCache_); // every finger moved: no layer to keep
    } else {
        const FingerLayerKey key{moving_, state_.hover, state_.selection, state_.shiftHeld, detailed};
        if (!gridValid || !fingerLayerValid_ || !(key == fingerLayerKey_)) {
            fingerLayer_ = gridCache_.copy();
            QPainter lp(&fingerLayer_);
            lp.setRenderHint(QPainter::Antialiasing);
            lp.setRenderHint(QPainter::TextAntialiasing);
            lp.setFont(font());
            paintFingers(lp, 0);
            fingerLayerKey_ = key;
            fingerLayerValid_ = true;
        }
        painter.drawPixmap(0, 0, fingerLayer_);
    }
    paintFingers(painter, 1);
    for (const auto& overlay : overlays_) {
        if (overlay->isShown()) {
            overlay->paint(painter, state_);
        }
    }
    palm_.paintBaseFrame(painter, state_);
    object_.paintLoads(painter, state_, metresPerNewton_);
    object_.paintHandles(painter, state_);
    object_.paintFrame(painter, state_);
    grid_.paintScaleBar(painter, state_, area, metresPerNewton_);
    paintStatusBadge(painter);
}

void GraspCanvas::setLayoutChecker(LayoutChecker* checker)
{
    verdict_->setLayoutChecker(checker);
}

void GraspCanvas::setVerdictModel(VerdictModel* model)
{
    if (verdict_ != nullptr) {
        disconnect(verdict_, nullptr, this, nullptr);
        if (verdict_->parent() == this) {
            verdict_->deleteLater();
        }
    }
    verdict_ = model;
    // Repaint for the badge when the shown verdict changes: the model signals a layout change
    // only when the error count it shows does, and the layout overlay repaints for the findings.
    connect(verdict_, &VerdictModel::changed, this, qOverload<>(&QWidget::update));
    update();
}

QString GraspCanvas::badgeText() const
{
    // The banner's words (AnalysisPanel, the same VerdictModel): "NO ANALYSIS" on both.
    return verdict_->shown().title.toUpper();
}

void GraspCanvas::paintStatusBadge(QPainter& painter)
{
    // One source for the verdict colours, and a layout error before the verdict.
    const AnalysisFormat::ShownVerdict& shown = verdict_->shown();
    const QString text = badgeText();
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QFontMetricsF fm(font);
    const QRectF pill(width() - fm.horizontalAdvance(text) - 40.0, 12.0, fm.horizontalAdvance(text) + 24.0,
                      fm.height() + 10.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(shown.colour);
    painter.drawRoundedRect(pill, pill.height() / 2.0, pill.height() / 2.0);
    painter.setPen(Qt::white);
    painter.drawText(pill, Qt::AlignCenter, text);
    if (shown.layoutInvalid) {
        // The mechanical verdict beneath, in small type.
        QFont small = font;
        small.setBold(false);
        small.setPointSizeF(font.pointSizeF() * 0.85);
        painter.setFont(small);
        const QString detail = tr("mechanically %1").arg(AnalysisFormat::verdictTitle(verdict_->verdict()).toLower());
        const QFontMetricsF sm(small);
        const QRectF below(width() - sm.horizontalAdvance(detail) - 28.0, pill.bottom() + 3.0,
                           sm.horizontalAdvance(detail) + 12.0, sm.height() + 2.0);
        painter.setPen(shown.colour);
        painter.drawText(below, Qt::AlignCenter, detail);
    }
    painter.setBrush(Qt::NoBrush);
    font.setBold(false);
    painter.setFont(font);
}

// ---- input -------------------------------------------------------------------------------

GraspRef GraspCanvas::pickAt(const QPointF& px, bool shift) const
{
    return CanvasPicker(fingers_, contacts_, object_, state_.view).pick(px, shift);
}

std::optional<QPointF> GraspCanvas::grabPoint(const GraspRef& ref, double along) const
{
    const auto finger = [this](int f) -> const FingerItem* {
        return f >= 0 && f < static_cast<int>(fingers_.size()) ? &fingers_[static_cast<std::size_t>(f)] : nullptr;
    };
    switch (ref.kind) {
    case RefKind::None:
        return std::nullopt;
    case RefKind::Object:
        return state_.view.toPx(object_.origin());
    case RefKind::CentreOfMass:
        if (object_.hasWeight()) {
            return state_.view.toPx(object_.centreOfMass());
        }
        return std::nullopt;
    case RefKind::OutlineHandle:
        if (ref.handle >= 0 && ref.handle < static_cast<int>(object_.handles().size())) {
            return state_.view.toPx(object_.handles()[static_cast<std::size_t>(ref.handle)].point);
        }
        return std::nullopt;
    case RefKind::Finger:
        if (const FingerItem* f = finger(ref.finger)) {
            return state_.view.toPx(f->basePoint());
        }
        return std::nullopt;
    case RefKind::Joint:
    case RefKind::LinkEnd: {
        const FingerItem* f = finger(ref.finger);
        if (f == nullptr || ref.joint < 0 || ref.joint >= static_cast<int>(f->links().size())) {
            return std::nullopt;
        }
        const FingerItem::LinkShape& link = f->links()[static_cast<std::size_t>(ref.joint)];
        return state_.view.toPx(ref.kind == RefKind::LinkEnd ? link.end : link.start + along * (link.end - link.start));
    }
    case RefKind::Contact:
        for (const ContactItem& c : contacts_) {
            if (c.ref() == ref) {
                return state_.view.toPx(c.point());
            }
        }
        return std::nullopt;
    }
    return std::nullopt;
}

CanvasMouse GraspCanvas::mouseAt(const QPointF& px, Qt::KeyboardModifiers modifiers) const
{
    return {px, state_.view.toModel(px), modifiers};
}

void GraspCanvas::updateHover(const QPointF& px, Qt::KeyboardModifiers modifiers)
{
    const bool shift = modifiers.testFlag(Qt::ShiftModifier);
    const GraspRef target = CanvasPicker(fingers_, contacts_, object_, state_.view).pick(px, shift);
    if (!(target == state_.hover) || shift != state_.shiftHeld) {
        state_.hover = target;
        state_.shiftHeld = shift;
        update();
    }
    setCursor(spaceHeld_ ? QCursor(Qt::OpenHandCursor) : select_.cursorFor(target, fingers_));
    QString tip;
    for (const auto& overlay : overlays_) {
        const QString t = overlay->isShown() ? overlay->toolTipAt(px, state_) : QString();
        if (!t.isEmpty()) {
            tip += (tip.isEmpty() ? QString() : QStringLiteral("<br>")) + t;
        }
    }
    if (tip.isEmpty()) {
        QToolTip::hideText();
    } else {
        QToolTip::showText(mapToGlobal(px.toPoint()), tip, this);
    }
    toolTipShown_ = !tip.isEmpty();
}

void GraspCanvas::mousePressEvent(QMouseEvent* event)
{
    const QPointF px = event->position();
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && spaceHeld_)) {
        panning_ = true;
        autoFit_ = false;
        lastPanPx_ = px;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton) {
        return;
    }
    if (drag_) { // a press while another drag is open (lost release): finish that one first
        drag_->release();
        drag_.reset();
    }
    const GraspRef target =
        CanvasPicker(fingers_, contacts_, object_, state_.view).pick(px, event->modifiers() & Qt::ShiftModifier);
    document_->setSelection(target);
    drag_ = select_.press(target, mouseAt(px, event->modifiers()), fingers_);
    if (drag_) {
        setCursor(drag_->cursor());
    }
}

void GraspCanvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF px = event->position();
    const Eigen::Vector2d m = state_.view.toModel(px);
    emit cursorMoved(toMm(m.x()), toMm(m.y()));
    if (panning_) {
        state_.view.origin += px - lastPanPx_;
        lastPanPx_ = px;
        update();
        return;
    }
    if (drag_) {
        drag_->move(mouseAt(px, event->modifiers()));
        return;
    }
    updateHover(px, event->modifiers());
}

void GraspCanvas::mouseReleaseEvent(QMouseEvent* event)
{
    if (panning_ && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        panning_ = false;
        updateHover(event->position(), event->modifiers());
        return;
    }
    if (event->button() == Qt::LeftButton && drag_) {
        drag_->release();
        drag_.reset();
        updateHover(event->position(), event->modifiers());
    }
}

void GraspCanvas::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0) {
        zoomAt(event->position(), std::pow(1.2, steps));
    }
    event->accept();
}

void GraspCanvas::keyPressEvent(QKeyEvent* event)
{
    const bool coarse = event->modifiers().testFlag(Qt::ShiftModifier);
    switch (event->key()) {
    case Qt::Key_Escape:
        if (drag_) {
            drag_->cancel();
            drag_.reset();
        } else {
            document_->setSelection({});
        }
        return;
    case Qt::Key_Space:
        if (!event->isAutoRepeat()) {
            spaceHeld_ = true;
            setCursor(Qt::OpenHandCursor);
        }
        return;
    case Qt::Key_Shift:
        state_.shiftHeld = true;
        update();
        break;
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down: {
        if (drag_) {
            return;
        }
        const int dx = event->key() == Qt::Key_Left ? -1 : event->key() == Qt::Key_Right ? 1 : 0;
        const int dy = event->key() == Qt::Key_Down ? -1 : event->key() == Qt::Key_Up ? 1 : 0;
        if (select_.nudge(document_->selection(), dx, dy, coarse, event->isAutoRepeat())) {
            return;
        }
        break;
    }
    default:
        break;
    }
    QWidget::keyPressEvent(event);
}

void GraspCanvas::keyReleaseEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        spaceHeld_ = false;
        setCursor(Qt::ArrowCursor);
        return;
    }
    if (event->key() == Qt::Key_Shift) {
        state_.shiftHeld = false;
        update();
    }
    QWidget::keyReleaseEvent(event);
}

void GraspCanvas::contextMenuEvent(QContextMenuEvent* event)
{
    if (drag_) {
        return;
    }
    const GraspRef target = CanvasPicker(fingers_, contacts_, object_, state_.view).pick(event->pos(), false);
    document_->setSelection(target);
    emit contextMenuRequested(event->globalPos());
}

void GraspCanvas::leaveEvent(QEvent*)
{
    if (!state_.hover.isNone()) {
        state_.hover = {};
        update();
    }
}

bool GraspCanvas::focusNextPrevChild(bool)
{
    return false; // keep Tab and the arrow keys on the canvas
}

} // namespace prehensile::widgets
