#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace prehensile::widgets {

class GraspDocument;

/// Equilibrium tools: the residual wrench G^fs, the dimension of the internal-force space, and
/// the edits Balance forces (with a minimum force), Scale internal force and Snap contact to
/// outline, each one undo step. When an edit is impossible the core's reason is shown.
class EquilibriumPanel : public QWidget {
    Q_OBJECT
public:
    explicit EquilibriumPanel(GraspDocument* document, QWidget* parent = nullptr);

    /// The edits (tests and menu actions call these); false with message() set when impossible.
    bool balance();
    bool scaleInternal();
    bool snapSelected();
    QString message() const;
    void setMinimumForce(double newtons);
    void setScaleFactor(double factor);

signals:
    void status(const QString& message);

private:
    void refresh();
    void say(const QString& text, bool error);

    GraspDocument* document_;
    QLabel* wrench_;
    QLabel* internal_;
    QDoubleSpinBox* minimumForce_;
    QDoubleSpinBox* factor_;
    QPushButton* balance_;
    QPushButton* scale_;
    QPushButton* snap_;
    QLabel* message_;
};

} // namespace prehensile::widgets
