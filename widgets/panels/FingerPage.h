#pragma once

#include "panels/PropertyPage.h"

class QLineEdit;
class QLabel;

namespace prehensile::widgets {

/// Properties of a finger: its name and the pose of its base in the grasp base frame.
class FingerPage : public PropertyPage {
    Q_OBJECT
public:
    explicit FingerPage(GraspDocument* document, QWidget* parent = nullptr);
    void refresh() override;

private:
    void editBase(int component, double value);

    QLineEdit* name_;
    ValueField* x_;
    ValueField* y_;
    ValueField* theta_;
    QLabel* summary_;
};

} // namespace prehensile::widgets
