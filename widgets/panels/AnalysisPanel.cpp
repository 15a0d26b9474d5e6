#include "panels/AnalysisPanel.h"

#include "document/GraspDocument.h"
#include "mechanics/FirstOrderMotion.h"
#include "model/PartPath.h"
#include "panels/MarginSummary.h"
#include "panels/plots/FullMarginRunner.h"
#include "presentation/AnalysisFormat.h"
#include "presentation/VerdictModel.h"

#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {

QTableWidget* makeTable(const QString& name, int rows, int columns, const QStringList& horizontal,
                        const QStringList& vertical)
{
    auto* t = new QTableWidget(rows, columns);
    t->setObjectName(name);
    t->setHorizontalHeaderLabels(horizontal);
    t->setVerticalHeaderLabels(vertical);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionMode(QAbstractItemView::ContiguousSelection);
    t->setFocusPolicy(Qt::NoFocus);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    t->verticalHeader()->setDefaultSectionSize(22);
    t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    t->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    t->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    t->setWordWrap(false);
    QFont mono(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::Monospace);
    mono.setPointSizeF(t->font().pointSizeF() * 0.95);
    t->setFont(mono);
    QFont header = t->horizontalHeader()->font();
    t->horizontalHeader()->setFont(header);
    t->verticalHeader()->setFont(header);
    return t;
}

void setCell(QTableWidget* t, int r, int c, const QString& text, const QString& exact = {})
{
    auto* item = t->item(r, c);
    if (item == nullptr) {
        item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        t->setItem(r, c, item);
    }
    if (item->text() != text) {
        item->setText(text);
    }
    if (item->toolTip() != exact) {
        item->setToolTip(exact);
    }
}

/// Every digit of a double, for a cell's tooltip.
QString exactly(double value)
{
    return QString::number(value, 'g', 17);
}

QLabel* heading(const QString& text)
{
    auto* l = new QLabel(text);
    l->setTextFormat(Qt::RichText);
    QFont f = l->font();
    f.setBold(true);
    l->setFont(f);
    l->setContentsMargins(0, 6, 0, 0);
    return l;
}

void fitHeight(QTableWidget* t)
{
    int h = t->horizontalHeader()->height() + 2 * t->frameWidth();
    for (int r = 0; r < t->rowCount(); ++r) {
        h += t->rowHeight(r);
    }
    t->setFixedHeight(h);
}

} // namespace

AnalysisPanel::Scales AnalysisPanel::scalesOf(const Analysis& a, const Grasp& g)
{
    Scales s;
    s.stiffness = a.stiffness.cwiseAbs().maxCoeff();
    for (const Finger& f : g.fingers) {
        for (const Contact& c : f.baseContacts) {
            s.force += std::abs(c.normalForce);
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                s.force += std::abs(c.normalForce);
            }
        }
    }
    for (const FingerAnalysis& f : a.fingers) {
        if (f.jointTorques.size() > 0) {
            s.torque = std::max(s.torque, f.jointTorques.cwiseAbs().maxCoeff());
        }
    }
    return s;
}

AnalysisPanel::AnalysisPanel(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), banner_(new QLabel), bannerDetail_(new QLabel), reason_(new QLabel),
      problems_(new QLabel), quality_(new QLabel), margin_(new QLabel), numbers_(new QWidget)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    banner_->setObjectName(QStringLiteral("verdictBanner"));
    banner_->setAlignment(Qt::AlignCenter);
    QFont bf = banner_->font();
    bf.setBold(true);
    bf.setPointSizeF(bf.pointSizeF() * 1.25);
    banner_->setFont(bf);
    banner_->setMinimumHeight(38);
    outer->setSpacing(0);
    outer->addWidget(banner_);
    bannerDetail_->setObjectName(QStringLiteral("verdictBannerDetail"));
    bannerDetail_->setAlignment(Qt::AlignCenter);
    bannerDetail_->setWordWrap(true);
    bannerDetail_->setVisible(false);
    outer->addWidget(bannerDetail_);

    scroll_ = new QScrollArea;
    auto* scroll = scroll_;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(10, 6, 10, 10);
    reason_->setWordWrap(true);
    reason_->setObjectName(QStringLiteral("verdictReason"));
    layout->addWidget(reason_);
    quality_->setObjectName(QStringLiteral("graspQuality"));
    quality_->setWordWrap(true);
    quality_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    quality_->setToolTip(tr("Force closure: the contacts, each pushing anywhere in its friction cone (the contact's "
                            "friction coefficient), can resist a load in every direction. Epsilon (Ferrari and "
                            "Canny): the largest load of every direction resisted with normal forces summing to "
                            "at most 1 N (L1) or each at most 1 N (L∞); moments over the object's radius of "
                            "gyration; both in N per N of normal force. docs/analysis.md, Grasp quality."));
    // The measures (force closure, load margin) as one block, without spacing between its lines.
    auto* measures = new QVBoxLayout;
    measures->setSpacing(0);
    measures->addWidget(quality_);
    layout->addLayout(measures);
    margin_->setObjectName(QStringLiteral("loadMargin"));
    margin_->setWordWrap(true);
    margin_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Two lines always: the full model's figure arrives from a worker thread after the edits pause,
    // and a line that grew then would move everything beneath it.
    margin_->setMinimumHeight(2 * margin_->fontMetrics().lineSpacing());
    measures->addWidget(margin_);
    problems_->setObjectName(QStringLiteral("problems"));
    problems_->setWordWrap(true);
    problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(problems_);

    auto* numbers = new QVBoxLayout(numbers_);
    numbers->setContentsMargins(0, 0, 0, 0);
    numbers->setSpacing(4);
    const QStringList xyz{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("ζ")};
    wrench_ = makeTable(QStringLiteral("wrench"), 1, 3,
                        {QStringLiteral("fₓ [N]"), QStringLiteral("f_y [N]"), QStringLiteral("m [Nm]")}, {"G"});
    stiffness_ = makeTable(QStringLiteral("stiffness"), 3, 3, xyz, xyz);
    eigen_ = makeTable(QStringLiteral("eigen"), 3, 5,
                       {QStringLiteral("λ"), QStringLiteral("unit"), QStringLiteral("vₓ"), QStringLiteral("v_y"),
                        QStringLiteral("v_ζ")},
                       {QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")});
    eigen_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    eigen_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    torques_ = makeTable(QStringLiteral("torques"), 0, 0, {}, {});
    // The eigenvalues first, then the stiffness they come from: they decide the verdict, and
    // the window's default layout keeps them in view without scrolling (heightThroughStiffness).
    numbers->addWidget(heading(tr("Eigenvalues and eigenvectors")));
    numbers->addWidget(eigen_);
    numbers->addWidget(heading(tr("Grasp stiffness H<sup>fs</sup> &nbsp;<span style='font-weight:normal'>"
                                  "(N/m, N/rad, Nm/rad)</span>")));
    numbers->addWidget(stiffness_);
    numbers->addWidget(heading(tr("Wrench G<sup>fs</sup>")));
    numbers->addWidget(wrench_);
    numbers->addWidget(heading(tr("Joint pre-torques τ<sub>a</sub> &nbsp;<span style='font-weight:normal'>"
                                  "(Nm revolute, N prismatic)</span>")));
    numbers->addWidget(torques_);
    layout->addWidget(numbers_);
    layout->addStretch(1);
    scroll->setWidget(body);
    outer->addWidget(scroll, 1);

    // The full model's margin comes later, from a worker thread; made before this panel listens to
    // the analysis, so it has heard of a change (and called its result stale) by the time we show it.
    marginRunner_ = FullMarginRunner::of(document_);
    connect(marginRunner_, &FullMarginRunner::resultChanged, this, &AnalysisPanel::showMargin);
    // A model of its own until the window gives the one every view shares (setVerdictModel); it
    // signals every new analysis.
    setVerdictModel(new VerdictModel(document_, this));
}

void AnalysisPanel::showMargin()
{
    const MarginSummary summary = MarginSummary::of(document_->analysis(), *marginRunner_);
    if (margin_->text() != summary.text || margin_->toolTip() != summary.toolTip) {
        margin_->setText(summary.text);
        margin_->setToolTip(summary.toolTip);
    }
}

int AnalysisPanel::heightThroughStiffness(int width) const
{
    // The panel's lines above the numbers wrap: their heights at this width, then the tables,
    // whose heights are fixed (fitHeight).
    QWidget* body = scroll_->widget();
    const QMargins m = body->layout()->contentsMargins();
    const int inner = std::max(width - m.left() - m.right(), 50);
    const int spacing = std::max(body->layout()->spacing(), 0);
    int h = banner_->sizeHint().height() + m.top();
    if (!bannerDetail_->isHidden()) {
        h += bannerDetail_->heightForWidth(width);
    }
    for (QLabel* l : {reason_, quality_, margin_}) {
        if (!l->isHidden() && !l->text().isEmpty()) {
            h += l->heightForWidth(inner) + spacing;
        }
    }
    if (numbers_->isHidden()) {
        return h + problems_->heightForWidth(inner) + m.bottom();
    }
    // Down to the stiffness table's bottom edge, in the numbers' own layout.
    QLayout* numbers = numbers_->layout();
    for (int i = 0; i < numbers->count(); ++i) {
        QWidget* w = numbers->itemAt(i)->widget();
        if (w == nullptr) {
            continue;
        }
        const bool fixed = w->minimumHeight() > 0 && w->minimumHeight() == w->maximumHeight();
        h += (fixed                    ? w->minimumHeight()
              : w->hasHeightForWidth() ? w->heightForWidth(inner)
                                       : w->sizeHint().height()) +
             numbers->spacing();
        if (w == stiffness_) {
            break;
        }
    }
    return h + m.bottom();
}

QString AnalysisPanel::bannerText() const
{
    return banner_->text();
}

QString AnalysisPanel::bannerDetailText() const
{
    return bannerDetail_->isHidden() ? QString() : bannerDetail_->text();
}

void AnalysisPanel::setLayoutChecker(LayoutChecker* checker)
{
    verdict_->setLayoutChecker(checker);
}

void AnalysisPanel::setVerdictModel(VerdictModel* model)
{
    if (verdict_ != nullptr) {
        disconnect(verdict_, nullptr, this, nullptr);
        if (verdict_->parent() == this) {
            verdict_->deleteLater();
        }
    }
    verdict_ = model;
    shownKey_ = -1;
    connect(verdict_, &VerdictModel::changed, this, &AnalysisPanel::showAnalysis);
    showAnalysis();
}

QString AnalysisPanel::qualityText() const
{
    return quality_->text();
}

QString AnalysisPanel::marginText() const
{
    return margin_->text();
}

QString AnalysisPanel::problemsText() const
{
    return problems_->isHidden() ? QString() : problems_->text();
}

void AnalysisPanel::showAnalysis()
{
    const Analysis& a = document_->analysis();
    const QColor colour = AnalysisFormat::verdictColour(a.verdict);
    if (shownKey_ != verdict_->key()) {
        // Style sheets are costly to apply: only when the shown verdict changes.
        const AnalysisFormat::ShownVerdict& shown = verdict_->shown();
        banner_->setText(shown.title.toUpper());
        banner_->setStyleSheet(
            QStringLiteral("QLabel { background: %1; color: white; padding: 6px; }").arg(shown.colour.name()));
        bannerDetail_->setText(shown.detail);
        bannerDetail_->setStyleSheet(QStringLiteral("QLabel { background: %1; color: white; padding: 0 6px 5px 6px; }")
                                         .arg(shown.colour.name()));
        bannerDetail_->setVisible(!shown.detail.isEmpty());
        shownKey_ = verdict_->key();
    }
    // Rounded to the digits it has, G^fs in display units, and the hints that name the fix: in a
    // few words, in full in the tooltip. A grasp that is not stable has no load margin to show, and
    // its line gives the hint its room (the eigenvalues and H^fs stay in view at 1280 x 800).
    QString reason = AnalysisFormat::reason(a, document_->grasp());
    const QString hintLine = AnalysisFormat::hintLine(a, document_->grasp());
    if (!hintLine.isEmpty()) {
        reason += QLatin1Char('\n') + hintLine;
    }
    if (reason_->text() != reason) {
        reason_->setText(reason);
        reason_->setToolTip(AnalysisFormat::hints(a, document_->grasp()));
    }
    margin_->setVisible(a.stable() || hintLine.isEmpty());

    // Force closure and epsilon: geometry and friction only, shown whatever the stiffness says.
    const GraspQuality& q = verdict_->quality();
    QString quality;
    if (q.forceClosure) {
        // One line: the unit (N per N of normal force) is in the tooltip.
        quality = tr("Force closure: yes · ε L1 %1 · ε L∞ %2")
                      .arg(q.epsilonL1, 0, 'g', 3)
                      .arg(q.epsilonLInfinity ? QString::number(*q.epsilonLInfinity, 'g', 3) : tr("not computed"));
    } else {
        quality = tr("Force closure: no: %1").arg(QString::fromStdString(q.error));
    }
    if (quality_->text() != quality) {
        quality_->setText(quality);
    }

    const Grasp& g = document_->grasp();
    // The loads themselves are on the canvas and the Object page; here what they leave.
    showMargin();

    if (!a.valid()) {
        QStringList lines;
        for (const GraspProblem& p : a.problems) {
            lines << QStringLiteral("• ") + AnalysisFormat::roundNumbers(QString::fromStdString(p.message));
        }
        if (lines.isEmpty()) {
            lines << tr("The grasp has no stiffness analysis.");
        }
        problems_->setText(lines.join(QLatin1Char('\n')));
        problems_->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(colour.darker(110).name()));
        problems_->setVisible(true);
        numbers_->setVisible(false);
        // Never leave stale numbers behind, even hidden.
        for (QTableWidget* t : {wrench_, stiffness_, eigen_}) {
            t->clearContents();
        }
        torques_->setRowCount(0);
        shownFingerNames_.clear();
        return;
    }
    problems_->setVisible(false);
    numbers_->setVisible(true);
    const Scales scales = scalesOf(a, document_->grasp());
    for (int c = 0; c < 3; ++c) {
        setCell(wrench_, 0, c, AnalysisFormat::number(a.wrench(c), scales.force), exactly(a.wrench(c)));
        for (int r = 0; r < 3; ++r) {
            setCell(stiffness_, r, c, AnalysisFormat::number(a.stiffness(r, c), scales.stiffness),
                    exactly(a.stiffness(r, c)));
        }
    }
    for (int p = 0; p < 3; ++p) {
        const Eigen::Vector3d v = a.eigenvectors.col(p);
        if (p >= 3 - a.immobilised) {
            // Rigid surfaces forbid this direction at first order: no finite stiffness to show.
            setCell(eigen_, p, 0, AnalysisFormat::number(a.eigenvalues(p), scales.stiffness),
                    tr("Immobilised at first order by the rigid surfaces: %1")
                        .arg(QString::fromStdString(describeDisplacement(v, objectSize(g)))));
        } else {
            setCell(eigen_, p, 0, AnalysisFormat::number(a.eigenvalues(p), scales.stiffness),
                    exactly(a.eigenvalues(p)));
        }
        setCell(eigen_, p, 1, AnalysisFormat::eigenvalueUnit(v));
        for (int k = 0; k < 3; ++k) {
            // Components of a unit vector to four decimals (they fit the column); all digits in the tooltip.
            setCell(eigen_, p, 2 + k, AnalysisFormat::unitComponent(v(k)), exactly(v(k)));
        }
        // Green positive, red negative, amber for a zero (marginal) mode.
        const QString shown = eigen_->item(p, 0)->text();
        // The verdicts' colours: a positive eigenvalue is stable's, a negative unstable's.
        const QColor tint = AnalysisFormat::verdictColour(shown == QStringLiteral("0") ? Verdict::Marginal
                                                          : a.eigenvalues(p) > 0.0     ? Verdict::Stable
                                                                                       : Verdict::Unstable);
        eigen_->item(p, 0)->setForeground(tint);
    }
    int joints = 0;
    for (const FingerAnalysis& f : a.fingers) {
        joints = std::max(joints, static_cast<int>(f.jointTorques.size()));
    }
    const bool reshaped =
        torques_->rowCount() != static_cast<int>(a.fingers.size()) || torques_->columnCount() != joints;
    if (reshaped) {
        torques_->setRowCount(static_cast<int>(a.fingers.size()));
        torques_->setColumnCount(joints);
        QStringList columns;
        for (int j = 0; j < joints; ++j) {
            columns << QStringLiteral("τ%1").arg(j + 1);
        }
        torques_->setHorizontalHeaderLabels(columns);
    }
    QStringList rows;
    for (std::size_t i = 0; i < a.fingers.size(); ++i) {
        const std::string& name = i < g.fingers.size() ? g.fingers[i].name : std::string();
        rows << (name.empty() ? QStringLiteral("finger %1").arg(i + 1) : QString::fromStdString(name));
        const Eigen::VectorXd& tau = a.fingers[i].jointTorques;
        for (int j = 0; j < joints; ++j) {
            setCell(torques_, static_cast<int>(i), j,
                    j < tau.size() ? AnalysisFormat::number(tau(j), scales.torque) : QStringLiteral("—"));
        }
    }
    if (rows != shownFingerNames_ || reshaped) {
        torques_->setVerticalHeaderLabels(rows);
        shownFingerNames_ = rows;
    }
    if (reshaped || !heightsFitted_) {
        for (QTableWidget* t : {wrench_, stiffness_, eigen_, torques_}) {
            fitHeight(t);
        }
        heightsFitted_ = true;
    }
}

} // namespace prehensile::widgets
