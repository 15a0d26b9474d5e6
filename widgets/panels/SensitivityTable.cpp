#include "panels/SensitivityTable.h"

#include "document/GraspDocument.h"
#include "mechanics/SensitivityRanking.h"
#include "panels/ShownRefresh.h"
#include "presentation/AnalysisFormat.h"

#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {

enum Column { Parameter, Value, Relative, ColumnCount };

constexpr int sensitivityRole = Qt::UserRole + 1;
constexpr int pathRole = Qt::UserRole + 2;

} // namespace

SensitivityTable::SensitivityTable(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), note_(new QLabel(this)), table_(new QTableWidget(this))
{
    setObjectName(QStringLiteral("sensitivityTable"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    note_->setWordWrap(true);
    note_->setTextFormat(Qt::RichText);
    layout->addWidget(note_);
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Effect on λ₁")});
    table_->horizontalHeaderItem(Relative)->setToolTip(
        tr("Relative sensitivity (p / λ₁) dλ₁/dp: a 1 % increase of p changes λ₁ by about this many per cent. "
           "Unit-free, so parameters of different units compare; the table is ranked by its size."));
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setTextElideMode(Qt::ElideMiddle);
    table_->setWordWrap(false);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
    // The name takes the width the numbers leave; the numbers are sized from the first rows
    // only (a grasp at the file limits has 7,200 rows).
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(Parameter, QHeaderView::Stretch);
    table_->horizontalHeader()->setResizeContentsPrecision(200);
    table_->horizontalHeader()->setStretchLastSection(false);
    layout->addWidget(table_, 1);
    pending_ = new QTimer(this);
    pending_->setSingleShot(true);
    pending_->setInterval(120);
    connect(pending_, &QTimer::timeout, this, &SensitivityTable::rebuild);
    // While shown, rebuilt once the edits pause; behind its dock tab, when the tab is selected.
    shown_ = new ShownRefresh(
        this, [this] { pending_->start(); },
        [this] {
            if (dirty_) {
                rebuild();
            }
        });
    connect(document_, &GraspDocument::analysisChanged, this, &SensitivityTable::scheduleRebuild);
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
        const Analysis& a = document_->analysis();
        const int i = table_->item(row, Parameter)->data(sensitivityRole).toInt();
        if (i < 0 || i >= static_cast<int>(a.sensitivities.size())) {
            return;
        }
        const Sensitivity& s = a.sensitivities[static_cast<std::size_t>(i)];
        document_->setSelection(s.contact < 0 ? GraspRef::jointRef(s.finger, s.joint)
                                              : GraspRef::contactRef(s.finger, s.joint, s.contact));
    });
    // A parameter the table ranks high is one to optimise: its context menu hands it on.
    table_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(table_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        const int row = table_->rowAt(at.y());
        if (row < 0) {
            return;
        }
        QMenu menu(this);
        const QString path = pathAt(row);
        menu.addAction(tr("Optimise this parameter"), this, [this, path] { emit optimiseRequested(path); });
        menu.exec(table_->viewport()->mapToGlobal(at));
    });
    rebuild();
}

void SensitivityTable::scheduleRebuild()
{
    dirty_ = true;
    shown_->request();
}

void SensitivityTable::flush() const
{
    if (dirty_) {
        const_cast<SensitivityTable*>(this)->rebuild();
    }
}

int SensitivityTable::rowCount() const
{
    flush();
    return table_->rowCount();
}

QString SensitivityTable::pathAt(int row) const
{
    flush();
    return table_->item(row, Parameter)->data(pathRole).toString();
}

QString SensitivityTable::labelAt(int row) const
{
    flush();
    return table_->item(row, Parameter)->text();
}

double SensitivityTable::relativeAt(int row) const
{
    flush();
    return table_->item(row, Relative)->data(Qt::UserRole).toDouble();
}

void SensitivityTable::rebuild()
{
    dirty_ = false;
    pending_->stop();
    const Analysis& a = document_->analysis();
    table_->setSortingEnabled(false);
    if (!a.valid()) {
        table_->setRowCount(0);
        note_->setText(tr("<span style='color:gray'>No analysis: the grasp is degenerate.</span>"));
        return;
    }
    const Grasp& g = document_->grasp();
    const std::vector<RankedSensitivity> ranked = rankSensitivities(a, g);
    double maxEffect = 0.0;
    for (const RankedSensitivity& r : ranked) {
        if (std::isfinite(r.relative)) {
            maxEffect = std::max(maxEffect, std::abs(r.relative));
        }
    }
    const QString lambdaUnit = AnalysisFormat::eigenvalueUnit(a.eigenvectors.col(0));
    // Filled with the columns fixed and sized once at the end: with ResizeToContents every
    // setItem re-measured its column, quadratic in the rows (minutes at the file limits).
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->setUpdatesEnabled(false);
    table_->setRowCount(static_cast<int>(ranked.size()));
    for (int row = 0; row < static_cast<int>(ranked.size()); ++row) {
        const RankedSensitivity& r = ranked[static_cast<std::size_t>(row)];
        const Sensitivity& s = a.sensitivities[static_cast<std::size_t>(r.index)];
        const QString path = QString::fromStdString(parameterPath(s));
        const QString unit = QString::fromUtf8(parameterUnit(s, g));
        auto* name = new QTableWidgetItem(QString::fromStdString(parameterLabel(s, g)));
        name->setData(sensitivityRole, r.index);
        name->setData(pathRole, path);
        name->setToolTip(tr("%1\np = %2 %3\ndλ₁/dp = %4, dλ₂/dp = %5, dλ₃/dp = %6 (%7 per %3)")
                             .arg(path)
                             .arg(r.value, 0, 'g', 6)
                             .arg(unit)
                             .arg(s.eigenvalueDerivatives(0), 0, 'g', 4)
                             .arg(s.eigenvalueDerivatives(1), 0, 'g', 4)
                             .arg(s.eigenvalueDerivatives(2), 0, 'g', 4)
                             .arg(lambdaUnit));
        table_->setItem(row, Parameter, name);
        auto* value = new QTableWidgetItem(QStringLiteral("%1 %2").arg(r.value, 0, 'g', 4).arg(unit));
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, Value, value);
        auto* relative =
            new QTableWidgetItem(std::isfinite(r.relative) ? QString::number(r.relative, 'f', 3) : QStringLiteral("—"));
        relative->setData(Qt::UserRole, r.relative);
        relative->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (std::isfinite(r.relative) && maxEffect > 0.0) {
            // Blue: raising p raises lambda_1 (helps); red: it lowers it.
            const double rel = std::abs(r.relative) / maxEffect;
            QColor c = r.relative >= 0 ? QColor(0x1c, 0x64, 0xd8) : QColor(0xd6, 0x2b, 0x2b);
            c.setAlphaF(static_cast<float>(0.08 + 0.35 * rel));
            relative->setBackground(c);
        }
        relative->setToolTip(name->toolTip());
        table_->setItem(row, Relative, relative);
    }
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(Parameter, QHeaderView::Stretch);
    table_->setUpdatesEnabled(true);
    note_->setText(tr("Ranked by effect on λ<sub>1</sub>: (p / λ<sub>1</sub>) dλ<sub>1</sub>/dp, the per cent "
                      "change of λ<sub>1</sub> for 1 % more p. <span style='color:#1c64d8'>Blue</span> stiffens "
                      "the weakest mode, <span style='color:#d62b2b'>red</span> weakens it. λ<sub>1</sub> = %1 %2.")
                       .arg(std::isfinite(a.eigenvalues(0)) ? QString::number(a.eigenvalues(0), 'g', 4)
                                                            : tr("∞ (immobilised at first order)"))
                       .arg(lambdaUnit));
}

} // namespace prehensile::widgets
