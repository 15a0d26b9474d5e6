#include "window/DialogFocus.h"

#include <QApplication>
#include <QDialog>
#include <QEvent>
#include <QTimer>
#include <QWidget>

namespace prehensile::widgets {

DialogFocus::DialogFocus(QWidget* window, QWidget* fallback) : QObject(window), window_(window), fallback_(fallback)
{
    qApp->installEventFilter(this);
}

bool DialogFocus::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Hide && watched->isWidgetType()) {
        const auto* dialog = qobject_cast<QDialog*>(watched);
        if (dialog != nullptr && dialog->isWindow() && window_ != nullptr && dialog != window_) {
            // After the dialog has gone: another dialog may be opening in its place.
            QTimer::singleShot(0, this, &DialogFocus::restore);
        }
    }
    return QObject::eventFilter(watched, event);
}

void DialogFocus::restore()
{
    if (window_ == nullptr || !window_->isVisible() || QApplication::activeModalWidget() != nullptr ||
        QApplication::activePopupWidget() != nullptr) {
        return;
    }
    if (!window_->isActiveWindow()) {
        window_->activateWindow();
    }
    QWidget* focus = window_->focusWidget();
    if (focus == nullptr && fallback_ != nullptr) {
        focus = fallback_;
    }
    if (focus != nullptr && !focus->hasFocus()) {
        focus->setFocus(Qt::ActiveWindowFocusReason);
    }
}

} // namespace prehensile::widgets
