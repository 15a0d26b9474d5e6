#pragma once

#include "model/Joint.h"
#include "panels/ValueField.h"

#include <QObject>
#include <array>
#include <functional>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QGroupBox;
class QPushButton;
class QVBoxLayout;
class QWidget;

namespace prehensile::widgets {

/// The surface of a link on the joint page: which element is edited (the box's long faces or one
/// profile segment), the segment's shape (side, position, surface offset, normal tilt, kappa_f,
/// half length) and the element's material (S_p, rigid axes, friction, contact model). A segment
/// without a material of its own takes the link's; ticking "Own material" gives it a copy. Every
/// edit is one joint edit pushed through the page (`Push`), so it is one undo step, validated by
/// the core like any other joint edit. Contacts that lie on an element follow it (the document
/// derives them, geometry/ContactGeometry.h).
class ProfileSection : public QObject {
    Q_OBJECT
public:
    using Push = std::function<void(const Joint& after, const QString& what, ValueField* field)>;
    using AddField =
        std::function<ValueField*(const QString& label, const FieldSpec& spec, const QString& name, QFormLayout* into)>;
    using Current = std::function<const Joint*()>;

    ProfileSection(QWidget* page, QVBoxLayout* into, const AddField& addField, Push push, Current current);

    /// Shows the joint's link; keeps the chosen element when it still exists.
    void refresh(const Joint& joint);
    /// The element edited: -1 the box faces, else the segment's index.
    int element() const { return element_; }
    void setElement(int element);

private:
    /// The element's Rigid ticks (x, y, zeta), in a row of their own.
    QWidget* buildRigidRow(QWidget* parent);
    void edit(ValueField* field, const QString& what, const std::function<void(Link&, double)>& apply, double v);
    void editMaterial(ValueField* field, const QString& what,
                      const std::function<void(SurfaceMaterial&, double)>& apply, double v);
    void pushLink(const Link& link, const QString& what, ValueField* field);
    void addSegment();
    void removeSegment();
    void showElements(const Link& link);
    /// The material the chosen element uses (the link's for the faces or a segment without its own).
    static const SurfaceMaterial& shownMaterial(const Link& link, int element);
    /// The material an edit of the chosen element changes: the segment's own, else the link's.
    static SurfaceMaterial& editedMaterial(Link& link, int element);

    Push push_;
    Current current_;
    QGroupBox* box_;
    QComboBox* elements_;
    QPushButton* add_;
    QPushButton* remove_;
    QWidget* segmentFields_;
    QComboBox* side_;
    ValueField* position_;
    ValueField* offset_;
    ValueField* tilt_;
    ValueField* kappa_;
    ValueField* halfLength_;
    QCheckBox* ownMaterial_;
    std::array<ValueField*, 3> stiffness_{};
    std::array<QCheckBox*, 3> rigid_{};
    ValueField* friction_;
    QComboBox* model_;
    int element_ = -1;
};

} // namespace prehensile::widgets
