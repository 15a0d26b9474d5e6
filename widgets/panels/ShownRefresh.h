#pragma once

#include <QObject>
#include <functional>

class QWidget;

namespace prehensile::widgets {

/// Refreshes a view only while it can be seen: request() calls `refresh` at once when `widget` is
/// visible, and otherwise once, when it is next shown. A panel behind a dock tab (Equilibrium,
/// Mode Animation, Plots) then does no work on the drag moves it is not shown for.
class ShownRefresh : public QObject {
public:
    ShownRefresh(QWidget* widget, std::function<void()> refresh);

    void request();
    bool pending() const { return pending_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* widget_;
    std::function<void()> refresh_;
    bool pending_ = false;
};

} // namespace prehensile::widgets
