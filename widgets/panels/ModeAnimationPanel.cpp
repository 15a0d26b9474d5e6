#include "panels/ModeAnimationPanel.h"

#include "document/GraspDocument.h"
#include "panels/ShownRefresh.h"
#include "presentation/AnalysisFormat.h"
#include "presentation/ModeAnimator.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>

namespace prehensile::widgets {

ModeAnimationPanel::ModeAnimationPanel(GraspDocument* document, ModeAnimator* animator, QWidget* parent)
    : QWidget(parent), document_(document), animator_(animator), mode_(new QComboBox(this)),
      amplitude_(new QDoubleSpinBox(this)), speed_(new QSlider(Qt::Horizontal, this)),
      play_(new QPushButton(tr("▶ Play"), this)), step_(new QPushButton(tr("Step"), this)),
      stop_(new QPushButton(tr("■ Stop"), this)), large_(new QCheckBox(tr("Large motion (energy minimum)"), this)),
      info_(new QLabel(this))
{
    setObjectName(QStringLiteral("modeAnimationPanel"));
    auto* form = new QFormLayout(this);
    mode_->addItems({tr("1 (weakest)"), tr("2"), tr("3")});
    amplitude_->setRange(0.05, 100.0);
    amplitude_->setDecimals(2);
    amplitude_->setValue(animator_->amplitude() * 1000.0);
    amplitude_->setSuffix(tr(" mm"));
    amplitude_->setToolTip(tr("How far the object's edge moves: eps = a v_p / |(v_x, v_y, L v_ζ)|, L the distance "
                              "from the object frame to its farthest contact, so a rotation mode turns the object "
                              "by a / L"));
    speed_->setRange(5, 300); // cycles per second × 100
    speed_->setValue(static_cast<int>(animator_->speed() * 100.0));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(play_);
    buttons->addWidget(step_);
    buttons->addWidget(stop_);
    info_->setWordWrap(true);
    info_->setTextFormat(Qt::RichText);
    form->addRow(tr("Mode"), mode_);
    form->addRow(tr("Amplitude"), amplitude_);
    form->addRow(tr("Speed"), speed_);
    form->addRow(buttons);
    form->addRow(large_);
    form->addRow(info_);
    play_->setObjectName(QStringLiteral("modePlay"));
    connect(mode_, &QComboBox::currentIndexChanged, this, [this](int i) {
        animator_->setMode(i);
        refresh();
    });
    connect(amplitude_, &QDoubleSpinBox::valueChanged, this, [this](double v) { animator_->setAmplitude(v / 1000.0); });
    connect(speed_, &QSlider::valueChanged, this, [this](int v) { animator_->setSpeed(v / 100.0); });
    connect(play_, &QPushButton::clicked, this,
            [this] { animator_->playing() ? animator_->pause() : animator_->play(); });
    connect(step_, &QPushButton::clicked, animator_, &ModeAnimator::step);
    connect(stop_, &QPushButton::clicked, animator_, &ModeAnimator::stop);
    connect(large_, &QCheckBox::toggled, animator_, &ModeAnimator::setLargeMotion);
    connect(animator_, &ModeAnimator::playingChanged, this,
            [this](bool playing) { play_->setText(playing ? tr("❚❚ Pause") : tr("▶ Play")); });
    // Refreshed while shown only: behind a dock tab it does no work per drag move.
    auto* shown = new ShownRefresh(this, [this] { refresh(); });
    connect(document_, &GraspDocument::analysisChanged, shown, &ShownRefresh::request);
    refresh();
}

void ModeAnimationPanel::refresh()
{
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        info_->setText(tr("<span style='color:gray'>No analysis.</span>"));
        return;
    }
    const int p = animator_->mode();
    const Eigen::Vector3d v = a.eigenvectors.col(p);
    if (p >= 3 - a.immobilised) {
        info_->setText(tr("λ<sub>%1</sub>: <b>immobilised at first order</b> by the rigid surfaces; nothing moves "
                          "along v<sub>%1</sub> = (%2, %3, %4)")
                           .arg(p + 1)
                           .arg(v.x(), 0, 'f', 3)
                           .arg(v.y(), 0, 'f', 3)
                           .arg(v.z(), 0, 'f', 3));
        return;
    }
    info_->setText(tr("λ<sub>%1</sub> = <b>%2 %3</b><br>v<sub>%1</sub> = (%4, %5, %6)")
                       .arg(p + 1)
                       .arg(a.eigenvalues(p), 0, 'g', 5)
                       .arg(AnalysisFormat::eigenvalueUnit(v))
                       .arg(v.x(), 0, 'f', 3)
                       .arg(v.y(), 0, 'f', 3)
                       .arg(v.z(), 0, 'f', 3));
}

} // namespace prehensile::widgets
