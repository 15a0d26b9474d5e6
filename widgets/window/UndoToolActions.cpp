#include "window/UndoToolActions.h"

#include <QAction>

namespace prehensile::widgets {

namespace {

/// A toolbar action with a fixed text that mirrors `menu`: enabled with it, its text (which
/// names the command) and shortcut in the tooltip, triggering it.
QAction* mirror(QAction* menu, const QString& text, QObject* parent)
{
    auto* a = new QAction(menu->icon(), text, parent);
    const auto follow = [a, menu] {
        a->setEnabled(menu->isEnabled());
        QString tip = menu->text();
        tip.remove(QLatin1Char('&'));
        if (!menu->shortcut().isEmpty()) {
            tip += QStringLiteral(" (%1)").arg(menu->shortcut().toString(QKeySequence::NativeText));
        }
        a->setToolTip(tip);
    };
    QObject::connect(menu, &QAction::changed, a, follow);
    QObject::connect(a, &QAction::triggered, menu, &QAction::trigger);
    follow();
    return a;
}

} // namespace

UndoToolActions::UndoToolActions(QAction* menuUndo, QAction* menuRedo, QObject* parent)
    : QObject(parent), undo_(mirror(menuUndo, tr("Undo"), this)), redo_(mirror(menuRedo, tr("Redo"), this))
{
}

} // namespace prehensile::widgets
