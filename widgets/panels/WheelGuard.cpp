#include "panels/WheelGuard.h"

#include <QAbstractScrollArea>
#include <QCoreApplication>
#include <QEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <QWidget>

namespace prehensile::widgets {

namespace {

class WheelGuard : public QObject {
public:
    using QObject::QObject;

    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() != QEvent::Wheel) {
            return false;
        }
        auto* field = qobject_cast<QWidget*>(watched);
        if (field == nullptr || field->hasFocus()) {
            return false;
        }
        // Not focused: the wheel is the panel's. Hand it to the scroll area around the field.
        for (QWidget* w = field->parentWidget(); w != nullptr; w = w->parentWidget()) {
            if (auto* area = qobject_cast<QAbstractScrollArea*>(w)) {
                QCoreApplication::sendEvent(area->verticalScrollBar(), event);
                return true;
            }
        }
        return true; // no panel to scroll: the field does not take it either
    }
};

WheelGuard* guard()
{
    static auto* instance = new WheelGuard(QCoreApplication::instance());
    return instance;
}

} // namespace

void wheelOnlyWhenFocused(QWidget* field)
{
    field->setFocusPolicy(Qt::StrongFocus);
    field->installEventFilter(guard());
}

} // namespace prehensile::widgets
