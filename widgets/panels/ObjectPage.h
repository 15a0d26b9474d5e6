#pragma once

#include "panels/PropertyPage.h"

class QLabel;

namespace prehensile::widgets {

/// The object reference frame (the frame eps_o and H^fs are expressed in) and the grasp summary.
class ObjectPage : public PropertyPage {
    Q_OBJECT
public:
    explicit ObjectPage(GraspDocument* document, QWidget* parent = nullptr);
    void refresh() override;

private:
    void editPose(int component, double value);

    ValueField* x_;
    ValueField* y_;
    ValueField* theta_;
    QLabel* summary_;
};

} // namespace prehensile::widgets
