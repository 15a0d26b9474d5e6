#pragma once

#include "model/Joint.h"
#include "panels/PropertyPage.h"

#include <functional>

class QComboBox;
class QLineEdit;

namespace prehensile::widgets {

class ProfileSection;

/// Properties of one joint and the link it drives: type, placement (offset angle), q0, the
/// joint stiffness s_a (logarithmic slider), link length and thickness. Units follow the type:
/// degrees and Nm/rad for revolute joints, mm and N/m for prismatic ones. The limits q_min and
/// q_max are text fields: a number in the display unit, or empty for no limit. Below them the
/// link's surface: its profile segments and materials (ProfileSection).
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
    /// A joint limit typed in display units (empty: none), `upper` for q_max.
    QLineEdit* limitField(const QString& label, const QString& name, bool upper);
    void editLimit(QLineEdit* field, bool upper);
    void showLimit(QLineEdit* field, double si, JointType type);
    void lastErrorBox(QLineEdit* field, const QString& message);

    QComboBox* type_;
    QComboBox* closing_;
    ValueField* offsetAngle_;
    ValueField* initialValue_;
    ValueField* stiffness_;
    ValueField* length_;
    ValueField* thickness_;
    ProfileSection* profile_;
    QLineEdit* minValue_;
    QLineEdit* maxValue_;
    JointType shownType_ = JointType::Revolute;
};

} // namespace prehensile::widgets
