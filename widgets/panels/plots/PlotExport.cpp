#include "panels/plots/PlotExport.h"

#include <QFileInfo>
#include <QSvgGenerator>
#include <qcustomplot.h>

namespace prehensile::widgets::PlotExport {

bool save(QCustomPlot* plot, const QString& filePath, QString* error)
{
    const QString suffix = QFileInfo(filePath).suffix().toLower();
    const int w = std::max(plot->width(), 640);
    const int h = std::max(plot->height(), 400);
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = plot->savePng(filePath, w, h, 2.0);
    } else if (suffix == QLatin1String("pdf")) {
        ok = plot->savePdf(filePath, w, h);
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setFileName(filePath);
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
    if (!ok && error != nullptr) {
        *error = QObject::tr("%1: could not be written").arg(filePath);
    }
    return ok && QFileInfo(filePath).size() > 0;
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
