#pragma once

#include "design/HandTemplate.h"

#include <QDialog>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QTimer;
class QDialogButtonBox;

namespace prehensile::widgets {

class NewHandPreview;

/// File > New Hand...: a hand from a template (buildHandFromTemplate) with a live preview. The
/// fields are those of HandTemplateSpec in display units (mm, N); every change rebuilds the hand
/// after a short pause, and the line under the preview says its verdict, or why no stable,
/// layout-valid grasp results and what to change. OK is enabled only for a stable, valid one.
class NewHandDialog : public QDialog {
    Q_OBJECT
public:
    explicit NewHandDialog(QWidget* parent = nullptr);

    HandTemplateSpec spec() const;
    /// The grasp of the last rebuild (stable and layout-valid when OK is enabled).
    const HandTemplateResult& result() const { return result_; }
    /// Rebuilds now (the preview otherwise waits for the pause after the last edit).
    void rebuild();

private:
    void templateChosen();
    void scheduleRebuild();

    QComboBox* template_ = nullptr;
    QSpinBox* fingers_ = nullptr;
    QSpinBox* phalanges_ = nullptr;
    QLineEdit* linkLengths_ = nullptr;
    QDoubleSpinBox* thickness_ = nullptr;
    QDoubleSpinBox* palmWidth_ = nullptr;
    QComboBox* object_ = nullptr;
    QDoubleSpinBox* sizeA_ = nullptr;
    QDoubleSpinBox* sizeB_ = nullptr;
    QComboBox* contactModel_ = nullptr;
    QDoubleSpinBox* friction_ = nullptr;
    QDoubleSpinBox* squeeze_ = nullptr;
    NewHandPreview* preview_ = nullptr;
    QLabel* verdict_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
    QTimer* pause_ = nullptr;
    HandTemplateResult result_;
};

} // namespace prehensile::widgets
