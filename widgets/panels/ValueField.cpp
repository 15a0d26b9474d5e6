#include "panels/ValueField.h"

#include "panels/WheelGuard.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {
constexpr int sliderSteps = 1000;
}

ValueField::ValueField(const FieldSpec& spec, QWidget* parent)
    : QWidget(parent), spin_(new QDoubleSpinBox(this)), slider_(new QSlider(Qt::Horizontal, this))
{
    wheelOnlyWhenFocused(spin_);
    wheelOnlyWhenFocused(slider_);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8);
    spin_->setKeyboardTracking(false);
    spin_->setAlignment(Qt::AlignRight);
    spin_->setMinimumWidth(118);
    slider_->setRange(0, sliderSteps);
    slider_->setMinimumWidth(80);
    layout->addWidget(spin_, 3);
    layout->addWidget(slider_, 2);
    setSpec(spec);

    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double shown) {
        if (updating_) {
            return;
        }
        syncSlider();
        emit edited(shown / spec_.displayPerSi);
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
        if (updating_) {
            return;
        }
        const double shown = sliderValue(position);
        {
            const QSignalBlocker block(spin_);
            spin_->setValue(shown);
        }
        emit edited(spin_->value() / spec_.displayPerSi);
    });
    connect(slider_, &QSlider::sliderPressed, this, &ValueField::gestureStarted);
    connect(slider_, &QSlider::sliderReleased, this, &ValueField::gestureFinished);
}

void ValueField::setSpec(const FieldSpec& spec)
{
    const double si = value();
    spec_ = spec;
    updating_ = true;
    spin_->setDecimals(spec.decimals);
    spin_->setRange(spec.minimum, spec.maximum);
    spin_->setSingleStep(spec.step);
    spin_->setSuffix(spec.unit.isEmpty() ? QString() : QStringLiteral(" ") + spec.unit);
    slider_->setVisible(spec.scale != SliderScale::None);
    updating_ = false;
    setValue(si);
}

void ValueField::setValue(double si)
{
    if (std::abs(spin_->value() - si * spec_.displayPerSi) < 0.5 * std::pow(10.0, -spec_.decimals)) {
        return; // shows the same digits already: nothing to redraw
    }
    updating_ = true;
    spin_->setValue(si * spec_.displayPerSi);
    syncSlider();
    updating_ = false;
}

double ValueField::value() const
{
    return spin_->value() / spec_.displayPerSi;
}

void ValueField::setError(const QString& message)
{
    spin_->setToolTip(message);
    spin_->setStyleSheet(message.isEmpty() ? QString()
                                           : QStringLiteral("QDoubleSpinBox { border: 2px solid #d63a3a; }"));
    setProperty("error", message);
}

void ValueField::syncSlider()
{
    const bool old = updating_;
    updating_ = true;
    slider_->setValue(sliderPosition(spin_->value()));
    updating_ = old;
}

int ValueField::sliderPosition(double shown) const
{
    double t = 0.0;
    if (spec_.scale == SliderScale::Log) {
        const double lo = std::log(spec_.sliderMinimum);
        const double hi = std::log(spec_.sliderMaximum);
        t = shown > 0.0 ? (std::log(shown) - lo) / (hi - lo) : 0.0;
    } else {
        t = (shown - spec_.sliderMinimum) / (spec_.sliderMaximum - spec_.sliderMinimum);
    }
    return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * sliderSteps));
}

double ValueField::sliderValue(int position) const
{
    const double t = static_cast<double>(position) / sliderSteps;
    double shown = 0.0;
    if (spec_.scale == SliderScale::Log) {
        shown = spec_.sliderMinimum * std::pow(spec_.sliderMaximum / spec_.sliderMinimum, t);
        // Three significant digits read better than the raw exponential.
        const double magnitude = std::pow(10.0, std::floor(std::log10(shown)) - 2.0);
        shown = std::round(shown / magnitude) * magnitude;
    } else {
        shown = spec_.sliderMinimum + t * (spec_.sliderMaximum - spec_.sliderMinimum);
    }
    return shown;
}

} // namespace prehensile::widgets
