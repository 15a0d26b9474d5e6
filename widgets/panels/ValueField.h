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
/// drag is bracketed by gestureStarted() / gestureFinished() so it becomes one undo step. A drag
/// moves the value relative to where it was at the press, ten times more finely with Shift held,
/// and gives back exactly the pressed value when it returns to the press position.
class ValueField : public QWidget {
    Q_OBJECT
public:
    explicit ValueField(const FieldSpec& spec, QWidget* parent = nullptr);

    void setSpec(const FieldSpec& spec);
    const FieldSpec& spec() const { return spec_; }
    /// Shows an SI value without emitting edited().
    void setValue(double si);
    double value() const;
    /// Marks the field as refusing a value (empty: clears the mark).
    void setError(const QString& message);
    /// A value without a number (a rigid axis): the field shows `text`, disabled, until called
    /// with an empty text; setValue meanwhile only remembers the value.
    void setFixedText(const QString& text);
    QDoubleSpinBox* spinBox() const { return spin_; }
    QSlider* slider() const { return slider_; }

signals:
    void edited(double si);
    void gestureStarted();
    void gestureFinished();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    double dragValue(int position);
    int sliderPosition(double display) const;
    double sliderValue(int position) const;
    void syncSlider();

    FieldSpec spec_;
    QDoubleSpinBox* spin_;
    QSlider* slider_;
    bool updating_ = false;
    bool dragging_ = false;   ///< between sliderPressed and sliderReleased
    bool fine_ = false;       ///< Shift held at the last mouse event on the slider
    double si_ = 0.0;         ///< the SI value last shown or edited, to the last digit
    double pressShown_ = 0.0; ///< the shown value at the press
    double pressSi_ = 0.0;    ///< si_ at the press
    int lastPosition_ = 0;    ///< the slider position at the last move
    int offset_ = 0;          ///< distance dragged since the press, in 1/fineFactor slider steps
    QString fixedText_;       ///< setFixedText's; empty: the field shows its number
};

} // namespace prehensile::widgets
