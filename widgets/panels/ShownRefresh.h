#pragma once

#include <QObject>
#include <functional>

class QWidget;

namespace prehensile::widgets {

/// Refreshes a view only while it can be seen: request() calls `refresh` at once when `widget` is
/// on the screen, and otherwise once, when it is next shown. A panel behind a dock tab
/// (Equilibrium, Mode Animation, Plots) then does no work on the drag moves it is not shown for.
///
/// "On the screen" is not QWidget::isVisible(): the docks of one tab group are all visible, the
/// current one raised over the others. It is a non-empty visibleRegion(); the view is refreshed
/// when it is shown, resized into view, or its dock's tab is selected (visibilityChanged).
class ShownRefresh : public QObject {
public:
    /// `caughtUp` runs instead of `refresh` for a request held while hidden (default: `refresh`),
    /// for a view that refreshes late while shown (after the edits pause) but at once when shown.
    ShownRefresh(QWidget* widget, std::function<void()> refresh, std::function<void()> caughtUp = {});

    void request();
    bool pending() const { return pending_; }
    /// Whether the widget can be seen: shown, and not covered by the other docks of its tab group.
    bool shown() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void watchDock();
    void catchUp();

    QWidget* widget_;
    std::function<void()> refresh_;
    std::function<void()> caughtUp_;
    bool pending_ = false;
    bool dockWatched_ = false;
};

} // namespace prehensile::widgets
