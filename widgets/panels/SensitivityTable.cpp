#include "panels/SensitivityTable.h"

#include "document/GraspDocument.h"
#include "mechanics/ParameterPath.h"
#include "panels/AnalysisFormat.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace prehensile::widgets {

namespace {

enum Column { Parameter, Value, Unit, Weakest, Second, Third, ColumnCount };

constexpr int sensitivityRole = Qt::UserRole + 1;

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
    table_->setHorizontalHeaderLabels(
        {tr("Parameter"), tr("Value"), tr("Unit"), tr("dλ₁/dp (λ_min)"), tr("dλ₂/dp"), tr("dλ₃/dp")});
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Columns are sized from the first rows only: a grasp at the file limits has 7,200 rows.
    table_->horizontalHeader()->setResizeContentsPrecision(200);
    table_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(table_, 1);
    pending_ = new QTimer(this);
    pending_->setSingleShot(true);
    pending_->setInterval(120);
    connect(pending_, &QTimer::timeout, this, &SensitivityTable::rebuild);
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
    rebuild();
}

void SensitivityTable::scheduleRebuild()
{
    dirty_ = true;
    if (isVisible()) {
        pending_->start();
    }
}

void SensitivityTable::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (dirty_) {
        rebuild();
    }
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
    return table_->item(row, Parameter)->text();
}

double SensitivityTable::weakestDerivativeAt(int row) const
{
    flush();
    return table_->item(row, Weakest)->data(Qt::UserRole).toDouble();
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
    std::vector<int> order(a.sensitivities.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return std::abs(a.sensitivities[x].eigenvalueDerivatives(0)) >
               std::abs(a.sensitivities[y].eigenvalueDerivatives(0));
    });
    Grasp copy = document_->grasp();
    double maxEffect = 0.0;
    for (const Sensitivity& s : a.sensitivities) {
        maxEffect = std::max(maxEffect, std::abs(s.eigenvalueDerivatives(0)));
    }
    // Filled with the columns fixed and sized once at the end: with ResizeToContents every
    // setItem re-measured its column, quadratic in the rows (minutes at the file limits).
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->setUpdatesEnabled(false);
    table_->setRowCount(static_cast<int>(order.size()));
    for (int row = 0; row < static_cast<int>(order.size()); ++row) {
        const Sensitivity& s = a.sensitivities[order[row]];
        const std::string path = parameterPath(s);
        auto* name = new QTableWidgetItem(QString::fromStdString(path));
        name->setData(sensitivityRole, order[row]);
        table_->setItem(row, Parameter, name);
        const ParameterResolution r = resolveParameter(copy, path);
        table_->setItem(row, Value,
                        new QTableWidgetItem(r.ok() ? QString::number(r.ref.value(), 'g', 5) : QStringLiteral("—")));
        table_->setItem(row, Unit, new QTableWidgetItem(QString::fromUtf8(parameterUnit(s, document_->grasp()))));
        for (int p = 0; p < 3; ++p) {
            const double d = s.eigenvalueDerivatives(p);
            auto* item = new QTableWidgetItem(AnalysisFormat::number(d, maxEffect));
            item->setData(Qt::UserRole, d);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (p == 0 && maxEffect > 0.0) {
                // Blue: raising p raises lambda_min (helps); red: it lowers it.
                const double rel = std::abs(d) / maxEffect;
                QColor c = d >= 0 ? QColor(0x1c, 0x64, 0xd8) : QColor(0xd6, 0x2b, 0x2b);
                c.setAlphaF(static_cast<float>(0.08 + 0.35 * rel));
                item->setBackground(c);
            }
            table_->setItem(row, Weakest + p, item);
        }
    }
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setUpdatesEnabled(true);
    note_->setText(tr("d λ<sub>p</sub> / dp for every parameter, largest effect on λ<sub>min</sub> first. "
                      "<span style='color:#1c64d8'>Blue</span>: increasing p stiffens the weakest mode; "
                      "<span style='color:#d62b2b'>red</span>: it weakens it. λ<sub>1</sub> is in %1.")
                       .arg(AnalysisFormat::eigenvalueUnit(a.eigenvectors.col(0))));
}

} // namespace prehensile::widgets
