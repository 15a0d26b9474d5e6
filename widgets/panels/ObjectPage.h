#pragma once

#include "model/Grasp.h"
#include "model/ObjectShape.h"
#include "panels/PropertyPage.h"

#include <functional>

class QComboBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace prehensile::widgets {

/// The object reference frame (the frame eps_o and H^fs are expressed in), the object outline
/// (kind, sizes, placement in the object frame, the vertices of a rounded polygon), the
/// loads (mass, centre of mass, gravity, external wrench), the project's name and description, and
/// the grasp summary. Every outline edit is one undoable command; a value the core
/// refuses is refused at its field with the core's message.
class ObjectPage : public PropertyPage {
    Q_OBJECT
public:
    explicit ObjectPage(GraspDocument* document, QWidget* parent = nullptr);
    void refresh() override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void editTexts(const std::string& name, const std::string& description, const QString& text);
    /// The Loads box (mass, centre of mass, gravity, external wrench) and the Project box (name,
    /// description), below the outline.
    void buildLoadBox(const FieldSpec& length);
    void buildProjectBox();
    void editPose(int component, double value);
    void editShape(const std::function<void(ObjectShape&)>& change, ValueField* field, const QString& text = {});
    void changeKind(int index);
    void editVertex(int row, int column);
    void addVertex();
    void removeVertex();
    void editLoad(const std::function<void(ObjectLoad&)>& change, ValueField* field, const QString& text);

    ValueField* x_;
    ValueField* y_;
    ValueField* theta_;
    QGroupBox* outlineBox_;
    QFormLayout* outlineForm_;
    QComboBox* kind_;
    ValueField* radius_;
    ValueField* semiAxisX_;
    ValueField* semiAxisY_;
    ValueField* length_;
    ValueField* placementX_;
    ValueField* placementY_;
    ValueField* placementTheta_;
    QTableWidget* vertices_;
    QPushButton* addVertex_;
    QPushButton* removeVertex_;
    QLabel* following_;
    QGroupBox* loadBox_;
    ValueField* mass_;
    ValueField* comX_;
    ValueField* comY_;
    ValueField* gravityX_;
    ValueField* gravityY_;
    ValueField* forceX_;
    ValueField* forceY_;
    ValueField* moment_;
    QLineEdit* projectName_;
    QPlainTextEdit* description_;
    QLabel* summary_;
    bool updatingTable_ = false;
};

} // namespace prehensile::widgets
