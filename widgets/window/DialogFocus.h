#pragma once

#include <QObject>
#include <QPointer>

class QWidget;

namespace prehensile::widgets {

/// Gives the keyboard back to a window when a dialog over it closes. Without a window manager
/// to re-activate it (a bare X server, a kiosk session), the main window stayed inactive after a
/// message box or a file dialog, and Ctrl+Z did nothing until a click. The window's own last focus
/// widget gets the focus again, or `fallback` when it had none.
class DialogFocus : public QObject {
    Q_OBJECT
public:
    DialogFocus(QWidget* window, QWidget* fallback);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void restore();

    QPointer<QWidget> window_;
    QPointer<QWidget> fallback_;
};

} // namespace prehensile::widgets
