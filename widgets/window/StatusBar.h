#pragma once

#include <QStatusBar>

namespace prehensile::widgets {

/// The window's status bar: a message longer than the room left of the permanent widgets (the
/// cursor position, the zoom, the verdict) is cut after its last whole word that fits, with an
/// ellipsis, and the whole message is the bar's tooltip. QStatusBar cut it mid-word.
/// currentMessage() stays the whole message.
class StatusBar : public QStatusBar {
    Q_OBJECT
public:
    explicit StatusBar(QWidget* parent = nullptr);

    /// The message as drawn: whole when it fits `width` px, else cut after a word, with "…".
    QString shownMessage(int width) const;
    /// The room for the message, in px: from the left edge to the first permanent widget.
    int messageWidth() const;

protected:
    void paintEvent(QPaintEvent* event) override;
};

} // namespace prehensile::widgets
