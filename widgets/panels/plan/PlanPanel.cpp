#include "panels/plan/PlanPanel.h"

#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"
#include "panels/plan/PlanRunner.h"
#include "panels/plan/PlanThumbnail.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>
#include <numbers>

namespace prehensile::widgets {

namespace {

/// Best candidates shown.
constexpr int shownCandidates = 10;
constexpr int thumbnailPx = 96;

QString objectiveText(const PlanResult& r, const PlanCandidate& c)
{
    const char* unit = r.objective == DesignObjective::LambdaMin    ? "N/m"
                       : r.objective == DesignObjective::LoadMargin ? "N"
                                                                    : "";
    return QString::number(c.objective, 'g', 4) +
           (unit[0] != '\0' ? QStringLiteral(" ") + QLatin1String(unit) : QString());
}

} // namespace

PlanPanel::PlanPanel(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), objective_(new QComboBox(this)), candidates_(new QSpinBox(this)),
      halfX_(new QDoubleSpinBox(this)), halfY_(new QDoubleSpinBox(this)), halfTheta_(new QDoubleSpinBox(this)),
      run_(new QPushButton(tr("Plan"), this)), cancel_(new QPushButton(tr("Cancel"), this)),
      apply_(new QPushButton(tr("Apply"), this)), thumbnails_(new QListWidget(this)), status_(new QLabel(this)),
      runner_(new PlanRunner(this)), poll_(new QTimer(this))
{
    setObjectName(QStringLiteral("planPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* form = new QFormLayout;
    objective_->setObjectName(QStringLiteral("planObjective"));
    objective_->addItem(tr("λ_min (unit-free)"), static_cast<int>(DesignObjective::LambdaMin));
    objective_->addItem(tr("Load margin (linear model)"), static_cast<int>(DesignObjective::LoadMargin));
    objective_->addItem(tr("ε L1"), static_cast<int>(DesignObjective::EpsilonL1));
    objective_->setToolTip(tr("What ranks the candidates, among those closed, in equilibrium and laid out "
                              "without error"));
    form->addRow(tr("Rank by"), objective_);
    candidates_->setObjectName(QStringLiteral("planCandidates"));
    candidates_->setRange(1, maxPlanCandidates);
    candidates_->setValue(PlanOptions{}.candidates);
    candidates_->setToolTip(tr("Candidates closed and analysed in all (about 1 ms each)"));
    form->addRow(tr("Candidates"), candidates_);
    const PlanOptions defaults;
    for (auto [box, value, suffix, name] :
         {std::tuple{halfX_, defaults.upperOffset.x * 1e3, " mm", "planHalfX"},
          std::tuple{halfY_, defaults.upperOffset.y * 1e3, " mm", "planHalfY"},
          std::tuple{halfTheta_, defaults.upperOffset.theta * 180.0 / std::numbers::pi, " deg", "planHalfTheta"}}) {
        box->setObjectName(QLatin1String(name));
        box->setDecimals(box == halfTheta_ ? 1 : 2);
        box->setRange(0.0, box == halfTheta_ ? 180.0 : 500.0);
        box->setValue(value);
        box->setSuffix(QLatin1String(suffix));
    }
    halfX_->setToolTip(tr("The object's x is searched this far either side of where it is"));
    halfY_->setToolTip(tr("The object's y is searched this far either side of where it is"));
    halfTheta_->setToolTip(tr("The object's angle is searched this far either side of where it is"));
    form->addRow(tr("x ±"), halfX_);
    form->addRow(tr("y ±"), halfY_);
    form->addRow(tr("θ ±"), halfTheta_);
    layout->addLayout(form);
    auto* buttons = new QHBoxLayout;
    run_->setObjectName(QStringLiteral("planRun"));
    cancel_->setObjectName(QStringLiteral("planCancel"));
    apply_->setObjectName(QStringLiteral("planApply"));
    apply_->setToolTip(tr("Take the chosen candidate into the design (one undo step)"));
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    buttons->addWidget(apply_);
    layout->addLayout(buttons);
    thumbnails_->setObjectName(QStringLiteral("planThumbnails"));
    thumbnails_->setViewMode(QListView::IconMode);
    thumbnails_->setIconSize(QSize(thumbnailPx, thumbnailPx));
    thumbnails_->setResizeMode(QListView::Adjust);
    thumbnails_->setMovement(QListView::Static);
    thumbnails_->setWrapping(true);
    thumbnails_->setUniformItemSizes(true);
    thumbnails_->setMinimumHeight(2 * thumbnailPx + 48);
    layout->addWidget(thumbnails_, 1);
    status_->setObjectName(QStringLiteral("planStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);
    cancel_->setEnabled(false);
    apply_->setEnabled(false);

    connect(run_, &QPushButton::clicked, this, &PlanPanel::plan);
    connect(cancel_, &QPushButton::clicked, this, &PlanPanel::cancel);
    connect(apply_, &QPushButton::clicked, this, &PlanPanel::apply);
    connect(thumbnails_, &QListWidget::currentRowChanged, this, [this](int row) {
        chosen_ = row;
        updateApply();
    });
    connect(runner_, &PlanRunner::finished, this, &PlanPanel::finished);
    connect(runner_, &PlanRunner::runningChanged, this, [this](bool running) {
        run_->setEnabled(!running);
        cancel_->setEnabled(running);
        running ? poll_->start() : poll_->stop();
    });
    poll_->setInterval(200);
    connect(poll_, &QTimer::timeout, this, [this] {
        setStatus(tr("Planning: %1 of %2 candidates closed").arg(runner_->done()).arg(candidates_->value()));
    });
    // A grasp edited since the plan: its candidates no longer apply to it.
    connect(document_, &GraspDocument::graspChanged, this, [this] { updateApply(); });
}

PlanOptions PlanPanel::options() const
{
    PlanOptions o;
    o.objective = static_cast<DesignObjective>(objective_->currentData().toInt());
    o.candidates = candidates_->value();
    const double x = halfX_->value() * 1e-3;
    const double y = halfY_->value() * 1e-3;
    const double t = halfTheta_->value() * std::numbers::pi / 180.0;
    o.lowerOffset = {-x, -y, -t};
    o.upperOffset = {x, y, t};
    o.keep = shownCandidates;
    return o;
}

void PlanPanel::setCandidates(int count)
{
    candidates_->setValue(count);
}

bool PlanPanel::plan()
{
    const PlanOptions o = options();
    if (const std::string why = planInputError(document_->grasp(), o); !why.empty()) {
        setStatus(tr("Cannot plan: %1").arg(QString::fromStdString(why)));
        return false;
    }
    result_.reset();
    chosen_ = -1;
    thumbnails_->clear();
    updateApply();
    ranOn_ = document_->grasp();
    runner_->start(ranOn_, o);
    setStatus(tr("Planning: 0 of %1 candidates closed").arg(o.candidates));
    return true;
}

void PlanPanel::cancel()
{
    if (runner_->running()) {
        runner_->cancel();
        setStatus(tr("Plan cancelled; nothing to apply"));
    }
}

void PlanPanel::finished(const PlanResult& result)
{
    result_ = result;
    thumbnails_->clear();
    const QPalette p = palette();
    for (std::size_t k = 0; k < result.grasps.size() && k < static_cast<std::size_t>(shownCandidates); ++k) {
        const PlanCandidate& c = result.candidates[static_cast<std::size_t>(result.kept[k])];
        const QPixmap pixmap = planThumbnail(result.grasps[k], thumbnailPx, p.color(QPalette::WindowText),
                                             p.color(QPalette::AlternateBase), p.color(QPalette::Highlight));
        auto* item =
            new QListWidgetItem(QIcon(pixmap), QStringLiteral("%1. %2").arg(k + 1).arg(objectiveText(result, c)));
        item->setToolTip(tr("x %1 mm, y %2 mm, θ %3 deg, squeeze %4 N: %5")
                             .arg(c.pose.x * 1e3, 0, 'f', 3)
                             .arg(c.pose.y * 1e3, 0, 'f', 3)
                             .arg(c.pose.theta * 180.0 / std::numbers::pi, 0, 'f', 2)
                             .arg(c.squeeze, 0, 'g', 4)
                             .arg(QString::fromLatin1(verdictName(c.verdict))));
        thumbnails_->addItem(item);
    }
    setStatus(QString::fromStdString(result.message));
    if (result.found && thumbnails_->count() > 0) {
        thumbnails_->setCurrentRow(0);
    }
    updateApply();
}

void PlanPanel::choose(int k)
{
    thumbnails_->setCurrentRow(k);
}

bool PlanPanel::apply()
{
    if (!result_ || chosen_ < 0 || chosen_ >= static_cast<int>(result_->grasps.size()) ||
        document_->grasp() != ranOn_) {
        return false;
    }
    const Grasp chosen = result_->grasps[static_cast<std::size_t>(chosen_)];
    const int rank = chosen_ + 1;
    result_.reset(); // applied: nothing more to apply or preview
    thumbnails_->clear();
    chosen_ = -1;
    document_->undoStack()->push(new ReplaceGraspCommand(document_, tr("Apply planned grasp"), ranOn_, chosen));
    updateApply();
    setStatus(tr("Applied the planned grasp ranked %1").arg(rank));
    return true;
}

void PlanPanel::updateApply()
{
    const bool ready =
        result_ && chosen_ >= 0 && chosen_ < static_cast<int>(result_->grasps.size()) && document_->grasp() == ranOn_;
    apply_->setEnabled(ready);
    emit previewChanged(ready ? std::optional<Grasp>(result_->grasps[static_cast<std::size_t>(chosen_)])
                              : std::nullopt);
}

void PlanPanel::waitForPlan()
{
    runner_->wait();
    QCoreApplication::processEvents();
}

int PlanPanel::thumbnailCount() const
{
    return thumbnails_->count();
}

void PlanPanel::setStatus(const QString& text)
{
    status_->setText(text);
    emit status(text);
}

QString PlanPanel::statusText() const
{
    return status_->text();
}

} // namespace prehensile::widgets
