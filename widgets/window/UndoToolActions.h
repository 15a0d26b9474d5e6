#pragma once

#include <QObject>

class QAction;

namespace prehensile::widgets {

/// The toolbar's Undo and Redo: fixed texts, the command they undo or redo in the tooltip
/// ("Undo Set fingers[0].base.x (Ctrl+Z)"). The Edit menu's actions name the command in their
/// text; on the toolbar such a text moved every button after it with each edit ("Add Finger"
/// between x = 284 and 422). They trigger the menu's actions, which own the shortcuts.
class UndoToolActions : public QObject {
    Q_OBJECT
public:
    UndoToolActions(QAction* menuUndo, QAction* menuRedo, QObject* parent);

    QAction* undo() const { return undo_; }
    QAction* redo() const { return redo_; }

private:
    QAction* undo_;
    QAction* redo_;
};

} // namespace prehensile::widgets
