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
    plot->setBackground(QBrush(QColor(0xff, 0xff, 0xff)));
    plot->setAntialiasedElements(QCP::aeAll);
    for (QCPAxis* axis : {plot->xAxis, plot->yAxis}) {
        axis->grid()->setPen(QPen(QColor(0xe3, 0xe7, 0xec), 1));
        axis->grid()->setZeroLinePen(QPen(QColor(0x8a, 0x94, 0xa3), 1));
        axis->setBasePen(QPen(QColor(0x5b, 0x67, 0x78)));
        axis->setTickPen(QPen(QColor(0x5b, 0x67, 0x78)));
        axis->setSubTickPen(QPen(QColor(0x8a, 0x94, 0xa3)));
        axis->setTickLabelColor(QColor(0x3a, 0x44, 0x52));
        axis->setLabelColor(QColor(0x2a, 0x33, 0x40));
    }
    plot->legend->setBrush(QBrush(QColor(255, 255, 255, 220)));
    plot->legend->setBorderPen(QPen(QColor(0xd0, 0xd6, 0xdd)));
}

} // namespace prehensile::widgets::PlotExport
