#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QSlider;

namespace prehensile::widgets {

enum class SliderScale { None, Linear, Log };

/// How a value is shown: its unit, the factor from SI to the shown number (1000 for mm), and
/// the slider's range in shown units (logarithmic for stiffnesses).
struct FieldSpec {
    QString unit;
    double displayPerSi = 1.0;
    int decimals = 3;
    double minimum = -1e9;
    double maximum = 1e9;
    SliderScale scale = SliderScale::Linear;
    double sliderMinimum = 0.0;
    double sliderMaximum = 1.0;
    double step = 0.1;
};

/// One parameter: a spin box with its unit and a slider. edited() carries the SI value; a slider
/// drag is bracketed by gestureStarted() / gestureFinished() so it becomes one undo step.
class ValueField : public QWidget {
    Q_OBJECT
public:
    explicit ValueField(const FieldSpec& spec, QWidget* parent = nullptr);

    void setSpec(const FieldSpec& spec);
    /// Shows an SI value without emitting edited().
    void setValue(double si);
    double value() const;
    /// Marks the field as refusing a value (empty: clears the mark).
    void setError(const QString& message);
    QDoubleSpinBox* spinBox() const { return spin_; }
    QSlider* slider() const { return slider_; }

signals:
    void edited(double si);
    void gestureStarted();
    void gestureFinished();

private:
    int sliderPosition(double display) const;
    double sliderValue(int position) const;
    void syncSlider();

    FieldSpec spec_;
    QDoubleSpinBox* spin_;
    QSlider* slider_;
    bool updating_ = false;
};

} // namespace prehensile::widgets
