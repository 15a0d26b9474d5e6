#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace prehensile::widgets {

class GraspDocument;
class ModeAnimator;

/// Controls of the eigenmode animation: the mode (weakest by default), amplitude, speed, play /
/// pause / step / stop, the large-motion option, and the mode's eigenvalue and shape.
class ModeAnimationPanel : public QWidget {
    Q_OBJECT
public:
    ModeAnimationPanel(GraspDocument* document, ModeAnimator* animator, QWidget* parent = nullptr);

private:
    void refresh();

    GraspDocument* document_;
    ModeAnimator* animator_;
    QComboBox* mode_;
    QDoubleSpinBox* amplitude_;
    QSlider* speed_;
    QPushButton* play_;
    QPushButton* step_;
    QPushButton* stop_;
    QCheckBox* large_;
    QLabel* info_;
};

} // namespace prehensile::widgets
