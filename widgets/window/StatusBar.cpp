#include "window/StatusBar.h"

#include <QPainter>
#include <QStyle>
#include <QStyleOption>

namespace prehensile::widgets {

namespace {

constexpr int messageMargin = 6; ///< px either side of the message, as QStatusBar leaves

} // namespace

StatusBar::StatusBar(QWidget* parent) : QStatusBar(parent)
{
    connect(this, &QStatusBar::messageChanged, this, [this](const QString& message) {
        setToolTip(shownMessage(messageWidth()) == message ? QString() : message);
    });
}

int StatusBar::messageWidth() const
{
    int right = width() - messageMargin;
    for (const QWidget* w : findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (w->isVisible() && w->x() > 0 && w->objectName() != QLatin1String("qt_sizegrip")) {
            right = std::min(right, w->x() - messageMargin);
        }
    }
    return std::max(right - messageMargin, 0);
}

QString StatusBar::shownMessage(int width) const
{
    const QString message = currentMessage();
    const QFontMetrics fm(font());
    if (fm.horizontalAdvance(message) <= width) {
        return message;
    }
    const QString ellipsis = QStringLiteral("…");
    // The longest run of whole words that fits with the ellipsis after it.
    QString shown;
    for (int space = message.indexOf(QLatin1Char(' ')); space > 0;
         space = message.indexOf(QLatin1Char(' '), space + 1)) {
        const QString head = message.left(space);
        if (fm.horizontalAdvance(head + ellipsis) > width) {
            break;
        }
        shown = head;
    }
    if (shown.isEmpty()) { // not even the first word fits: cut it, as QFontMetrics would
        return fm.elidedText(message, Qt::ElideRight, width);
    }
    while (shown.endsWith(QLatin1Char(',')) || shown.endsWith(QLatin1Char(':')) || shown.endsWith(QLatin1Char(';'))) {
        shown.chop(1);
    }
    return shown + ellipsis;
}

void StatusBar::paintEvent(QPaintEvent* event)
{
    if (currentMessage().isEmpty()) {
        QStatusBar::paintEvent(event);
        return;
    }
    // As QStatusBar paints a message (its panel, the permanent widgets' frames), the text cut
    // at a word.
    QPainter p(this);
    QStyleOption option;
    option.initFrom(this);
    style()->drawPrimitive(QStyle::PE_PanelStatusBar, &option, &p, this);
    for (QWidget* w : findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (w->isVisible() && w->x() > 0 && w->objectName() != QLatin1String("qt_sizegrip")) {
            QStyleOption frame(0);
            frame.rect = w->geometry().adjusted(-2, -1, 2, 1);
            frame.palette = palette();
            frame.state = QStyle::State_None;
            style()->drawPrimitive(QStyle::PE_FrameStatusBarItem, &frame, &p, w);
        }
    }
    p.setPen(palette().windowText().color());
    const int width = messageWidth();
    p.drawText(QRect(messageMargin, 0, width, height()), Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine,
               shownMessage(width));
}

} // namespace prehensile::widgets
