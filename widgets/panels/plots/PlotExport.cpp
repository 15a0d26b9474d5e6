#include "panels/plots/PlotExport.h"

#include "document/SafeSave.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qcustomplot.h>

namespace prehensile::widgets::PlotExport {

bool save(QCustomPlot* plot, const QString& filePath, QString* error)
{
    // Rendered in memory, then written through the one safe write: an export that fails leaves
    // any earlier file of that name as it was.
    const QString suffix = QFileInfo(filePath).suffix().toLower();
    const int w = std::max(plot->width(), 640);
    const int h = std::max(plot->height(), 400);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = plot->toPixmap(w, h, 2.0).save(&buffer, "PNG");
    } else if (suffix == QLatin1String("pdf")) {
        QPdfWriter pdf(&buffer);
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setPageSize(QPageSize(QSizeF(w, h), QPageSize::Point));
        pdf.setResolution(72);
        pdf.setTitle(QStringLiteral("Prehensile plot"));
        QCPPainter painter;
        if (painter.begin(&pdf)) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            plot->toPainter(&painter, w, h);
            ok = painter.end();
        }
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(QSize(w, h));
        svg.setViewBox(QRect(0, 0, w, h));
        svg.setTitle(QStringLiteral("Prehensile plot"));
        QCPPainter painter;
        if (painter.begin(&svg)) {
            plot->toPainter(&painter, w, h);
            ok = painter.end();
        }
    } else {
        if (error != nullptr) {
            *error = QObject::tr("%1: choose a .png, .svg or .pdf file").arg(filePath);
        }
        return false;
    }
    buffer.close();
    if (!ok || bytes.isEmpty()) {
        if (error != nullptr) {
            *error = QObject::tr("cannot write %1: the plot could not be rendered as %2").arg(filePath, suffix);
        }
        return false;
    }
    return writeBytesSafely(filePath, bytes, error);
}

void style(QCustomPlot* plot)
{
    style(plot, plot->palette());
}

void style(QCustomPlot* plot, const QPalette& palette)
{
    // The colours follow the palette: light on a light theme, dark on a dark one.
    const bool dark = palette.color(QPalette::Base).lightness() < 128;
    const QColor background = dark ? palette.color(QPalette::Base) : QColor(0xff, 0xff, 0xff);
    const QColor grid = dark ? QColor(0x3a, 0x40, 0x49) : QColor(0xe3, 0xe7, 0xec);
    const QColor zero = dark ? QColor(0x7a, 0x84, 0x93) : QColor(0x8a, 0x94, 0xa3);
    const QColor axisColour = dark ? QColor(0xa8, 0xb0, 0xbc) : QColor(0x5b, 0x67, 0x78);
    const QColor subTick = dark ? QColor(0x7a, 0x84, 0x93) : QColor(0x8a, 0x94, 0xa3);
    const QColor tickLabel = dark ? QColor(0xd0, 0xd5, 0xdc) : QColor(0x3a, 0x44, 0x52);
    const QColor label = dark ? QColor(0xe3, 0xe6, 0xea) : QColor(0x2a, 0x33, 0x40);
    plot->setBackground(QBrush(background));
    plot->setAntialiasedElements(QCP::aeAll);
    for (QCPAxisRect* rect : plot->axisRects()) {
        for (QCPAxis* axis : rect->axes()) {
            axis->grid()->setPen(QPen(grid, 1));
            axis->grid()->setZeroLinePen(QPen(zero, 1));
            axis->setBasePen(QPen(axisColour));
            axis->setTickPen(QPen(axisColour));
            axis->setSubTickPen(QPen(subTick));
            axis->setTickLabelColor(tickLabel);
            axis->setLabelColor(label);
        }
    }
    for (int k = 0; k < plot->plotLayout()->elementCount(); ++k) {
        if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(k))) {
            title->setTextColor(label);
        }
    }
    plot->legend->setBrush(QBrush(dark ? QColor(0x2b, 0x2f, 0x36, 230) : QColor(255, 255, 255, 220)));
    plot->legend->setBorderPen(QPen(dark ? QColor(0x4a, 0x50, 0x5a) : QColor(0xd0, 0xd6, 0xdd)));
    plot->legend->setTextColor(label);
}

} // namespace prehensile::widgets::PlotExport
