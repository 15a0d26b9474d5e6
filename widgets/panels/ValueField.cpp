#include "panels/ValueField.h"

#include "presentation/AnalysisFormat.h"

#include "panels/WheelGuard.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSpinBox>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {
constexpr int sliderSteps = 1000;
/// With Shift held, a slider drag moves the value this many times more slowly.
constexpr int fineFactor = 10;

/// `shown` rounded to `digits` significant digits.
double significant(double shown, int digits)
{
    if (!(shown != 0.0) || !std::isfinite(shown)) {
        return shown;
    }
    const double magnitude = std::pow(10.0, std::floor(std::log10(std::abs(shown))) - (digits - 1));
    return std::round(shown / magnitude) * magnitude;
}
} // namespace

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
    spin_->setMinimumWidth(96);
    slider_->setRange(0, sliderSteps);
    slider_->setMinimumWidth(48);
    slider_->setToolTip(tr("Drag to change the value; hold Shift for fine control (%1 times finer)").arg(fineFactor));
    slider_->installEventFilter(this);
    layout->addWidget(spin_, 3);
    layout->addWidget(slider_, 2);
    setSpec(spec);

    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double shown) {
        if (updating_) {
            return;
        }
        syncSlider();
        si_ = shown / spec_.displayPerSi;
        emit edited(si_);
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
        if (updating_) {
            return;
        }
        const double shown = dragging_ ? dragValue(position) : sliderValue(position);
        {
            const QSignalBlocker block(spin_);
            spin_->setValue(shown);
        }
        // Back at the press: the value the field had, to the last digit (not its shown rounding).
        si_ = dragging_ && offset_ == 0 ? pressSi_ : spin_->value() / spec_.displayPerSi;
        emit edited(si_);
    });
    connect(slider_, &QSlider::sliderPressed, this, [this] {
        dragging_ = true;
        pressShown_ = spin_->value();
        pressSi_ = si_;
        lastPosition_ = slider_->value();
        offset_ = 0;
        emit gestureStarted();
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] {
        dragging_ = false;
        syncSlider(); // the handle to the value (a fine drag moved the value less than the handle)
        emit gestureFinished();
    });
}

bool ValueField::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == slider_ && (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseMove)) {
        fine_ = (static_cast<QMouseEvent*>(event)->modifiers() & Qt::ShiftModifier) != 0;
    }
    return QWidget::eventFilter(watched, event);
}

double ValueField::dragValue(int position)
{
    // Relative to the value at the press, in steps of 1/fineFactor of a slider step: each move adds
    // its distance, fineFactor times less with Shift held, so Shift can be pressed and released in
    // a drag without a jump, and back at the start the value is exactly the one at the press.
    offset_ += (position - lastPosition_) * (fine_ ? 1 : fineFactor);
    lastPosition_ = position;
    if (offset_ == 0) {
        return pressShown_;
    }
    const double dt = static_cast<double>(offset_) / (static_cast<double>(sliderSteps) * fineFactor);
    double shown = 0.0;
    if (spec_.scale == SliderScale::Log && pressShown_ > 0.0) {
        shown = significant(pressShown_ * std::pow(spec_.sliderMaximum / spec_.sliderMinimum, dt), fine_ ? 4 : 3);
    } else {
        shown = pressShown_ + dt * (spec_.sliderMaximum - spec_.sliderMinimum);
    }
    // Within the slider's range, or as far out as the value already was.
    return std::clamp(shown, std::min(spec_.sliderMinimum, pressShown_), std::max(spec_.sliderMaximum, pressShown_));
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
    // Wide enough for a value of two digits and its unit ("10.0000 Nm/rad"): the 96 px of
    // every field cut "Nm/rad" to "Nm/ra". A longer value scrolls in its field.
    const QString longest = spin_->textFromValue(10.0) + spin_->suffix();
    QStyleOptionSpinBox option;
    option.initFrom(spin_);
    option.frame = spin_->hasFrame();
    option.buttonSymbols = spin_->buttonSymbols();
    option.subControls = QStyle::SC_All;
    option.rect = QRect(0, 0, 200, spin_->sizeHint().height());
    const int edit =
        spin_->style()->subControlRect(QStyle::CC_SpinBox, &option, QStyle::SC_SpinBoxEditField, spin_).width();
    const int chrome = option.rect.width() - edit; // the buttons and the frame
    spin_->setMinimumWidth(std::max(96, spin_->fontMetrics().horizontalAdvance(longest) + chrome + 4));
    slider_->setVisible(spec.scale != SliderScale::None);
    updating_ = false;
    setValue(si);
}

void ValueField::setFixedText(const QString& text)
{
    if (text == fixedText_) {
        return;
    }
    fixedText_ = text;
    updating_ = true;
    // QDoubleSpinBox shows its special text at its minimum.
    spin_->setSpecialValueText(text);
    if (!text.isEmpty()) {
        spin_->setValue(spin_->minimum());
        syncSlider();
    }
    updating_ = false;
    setEnabled(text.isEmpty());
    if (text.isEmpty()) { // the number again: the value setValue last remembered
        updating_ = true;
        spin_->setValue(si_ * spec_.displayPerSi);
        syncSlider();
        updating_ = false;
    }
}

void ValueField::setValue(double si)
{
    si_ = si;
    if (!fixedText_.isEmpty()) {
        return;
    }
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
    if (property("error").toString() == message) {
        return; // a style sheet, even an unchanged one, re-polishes the field and re-lays out the page
    }
    spin_->setToolTip(message);
    spin_->setStyleSheet(message.isEmpty() ? QString()
                                           : QStringLiteral("QDoubleSpinBox { border: 2px solid %1; }")
                                                 .arg(AnalysisFormat::verdictColour(Verdict::Unstable).name()));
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
        // Three significant digits read better than the raw exponential.
        shown = significant(spec_.sliderMinimum * std::pow(spec_.sliderMaximum / spec_.sliderMinimum, t), 3);
    } else {
        shown = spec_.sliderMinimum + t * (spec_.sliderMaximum - spec_.sliderMinimum);
    }
    return shown;
}

} // namespace prehensile::widgets
