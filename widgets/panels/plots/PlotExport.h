#pragma once

#include <QString>

class QCustomPlot;

namespace prehensile::widgets::PlotExport {

/// Writes the plot to `filePath` as PNG, SVG or PDF, chosen by the suffix; false with `error` set
/// when the suffix is unknown or the file cannot be written.
bool save(QCustomPlot* plot, const QString& filePath, QString* error = nullptr);

/// Applies the editor's look to a plot: fonts, grid, margins, legend.
void style(QCustomPlot* plot);

} // namespace prehensile::widgets::PlotExport
