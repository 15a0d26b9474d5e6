#pragma once

#include "model/Joint.h"
#include "panels/PropertyPage.h"

#include <functional>

class QComboBox;

namespace prehensile::widgets {

class ProfileSection;

/// Properties of one joint and the link it drives: type, placement (offset angle), q0, the
/// joint stiffness s_a (logarithmic slider), link length and thickness. Units follow the type:
/// degrees and Nm/rad for revolute joints, mm and N/m for prismatic ones. Below them the link's
/// surface: its profile segments and materials (ProfileSection).
class JointPage : public PropertyPage {
    Q_OBJECT
public:
    explicit JointPage(GraspDocument* document, QWidget* parent = nullptr);
    void refresh() override;

private:
    void edit(ValueField* field, const QString& what, const std::function<void(Joint&, double)>& apply, double value);
    void push(const Joint& after, const QString& what, ValueField* field);
    ValueField* jointField(const QString& label, const FieldSpec& spec, const QString& name, const QString& what,
                           std::function<void(Joint&, double)> apply);
    void applyUnits(JointType type);

    QComboBox* type_;
    QComboBox* closing_;
    ValueField* offsetAngle_;
    ValueField* initialValue_;
    ValueField* stiffness_;
    ValueField* length_;
    ValueField* thickness_;
    ProfileSection* profile_;
    JointType shownType_ = JointType::Revolute;
};

} // namespace prehensile::widgets
