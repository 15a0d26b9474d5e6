#include "panels/ShownRefresh.h"

#include <QEvent>
#include <QWidget>

namespace prehensile::widgets {

ShownRefresh::ShownRefresh(QWidget* widget, std::function<void()> refresh)
    : QObject(widget), widget_(widget), refresh_(std::move(refresh))
{
    widget_->installEventFilter(this);
}

void ShownRefresh::request()
{
    if (widget_->isVisible()) {
        pending_ = false;
        refresh_();
    } else {
        pending_ = true;
    }
}

bool ShownRefresh::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == widget_ && event->type() == QEvent::Show && pending_) {
        pending_ = false;
        refresh_();
    }
    return QObject::eventFilter(watched, event);
}

} // namespace prehensile::widgets
