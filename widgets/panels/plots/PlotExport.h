#pragma once

#include <QString>

class QCustomPlot;
class QPalette;

namespace prehensile::widgets::PlotExport {

/// Writes the plot to `filePath` as PNG, SVG or PDF, chosen by the suffix; false with `error` set
/// when the suffix is unknown or the file cannot be written.
bool save(QCustomPlot* plot, const QString& filePath, QString* error = nullptr);

/// Applies the editor's look to a plot: grid, axes, titles, legend, in the colours of its palette
/// (light or dark theme). PlotsPanel applies it again when the palette changes.
void style(QCustomPlot* plot);
void style(QCustomPlot* plot, const QPalette& palette);

} // namespace prehensile::widgets::PlotExport
