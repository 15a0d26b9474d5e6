#include "panels/ShownRefresh.h"

#include <QDockWidget>
#include <QEvent>
#include <QWidget>

namespace prehensile::widgets {

ShownRefresh::ShownRefresh(QWidget* widget, std::function<void()> refresh, std::function<void()> caughtUp)
    : QObject(widget), widget_(widget), refresh_(std::move(refresh)),
      caughtUp_(caughtUp ? std::move(caughtUp) : refresh_)
{
    widget_->installEventFilter(this);
}

bool ShownRefresh::shown() const
{
    return widget_->isVisible() && !widget_->visibleRegion().isEmpty();
}

void ShownRefresh::request()
{
    watchDock();
    if (shown()) {
        pending_ = false;
        refresh_();
    } else {
        pending_ = true;
    }
}

void ShownRefresh::watchDock()
{
    if (dockWatched_) {
        return;
    }
    // The panel is put in its dock after it is built: look for the dock on the first request.
    for (QWidget* w = widget_->parentWidget(); w != nullptr; w = w->parentWidget()) {
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            // Emitted when the dock's tab is selected, before the dock is raised: no region test.
            connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
                if (visible && pending_) {
                    pending_ = false;
                    caughtUp_();
                }
            });
            dockWatched_ = true;
            return;
        }
    }
}

void ShownRefresh::catchUp()
{
    if (pending_ && shown()) {
        pending_ = false;
        caughtUp_();
    }
}

bool ShownRefresh::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == widget_ && (event->type() == QEvent::Show || event->type() == QEvent::Resize)) {
        catchUp();
    }
    return QObject::eventFilter(watched, event);
}

} // namespace prehensile::widgets
