#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;

/// Every parameter the analysis differentiates (eq. 34-38) with d lambda_p / dp for the three
/// eigenvalues, sorted by |d lambda_min / dp| (largest effect first), its current value and unit.
/// Clicking a row selects the contact or joint the parameter belongs to.
class SensitivityTable : public QWidget {
    Q_OBJECT
public:
    explicit SensitivityTable(GraspDocument* document, QWidget* parent = nullptr);

    int rowCount() const;
    /// The project-file path of row `row`.
    QString pathAt(int row) const;
    /// d lambda_min / dp of row `row`.
    double weakestDerivativeAt(int row) const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    void rebuild();
    /// Rebuilds now if an analysis arrived since the last rebuild (for the accessors).
    void flush() const;
    /// Called on analysisChanged: the table is rebuilt once edits pause, and only when shown,
    /// so a drag (one analysis per mouse move) never waits for a full table layout.
    void scheduleRebuild();

    bool dirty_ = false;
    QTimer* pending_ = nullptr;

    GraspDocument* document_;
    QLabel* note_;
    QTableWidget* table_;
};

} // namespace prehensile::widgets
