#include "panels/ObjectPage.h"

#include "commands/ReplaceGraspCommand.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "geometry/OutlineHandles.h"
#include "geometry/PlacedContacts.h"
#include "model/Validation.h"
#include "panels/WheelGuard.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <iterator>

namespace prehensile::widgets {

namespace {

constexpr OutlineKind kindAt[] = {OutlineKind::None,    OutlineKind::Circle,         OutlineKind::Ellipse,
                                  OutlineKind::Stadium, OutlineKind::RoundedPolygon, OutlineKind::Path};
constexpr int kindCount = static_cast<int>(std::size(kindAt));

int indexOf(OutlineKind kind)
{
    for (int i = 0; i < kindCount; ++i) {
        if (kindAt[i] == kind) {
            return i;
        }
    }
    return 0;
}

} // namespace

ObjectPage::ObjectPage(GraspDocument* document, QWidget* parent) : PropertyPage(document, tr("Object frame"), parent)
{
    const FieldSpec length{QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, -100.0, 100.0, 0.5};
    const FieldSpec angle{QStringLiteral("°"), degPerRad, 2, -3600.0, 3600.0, SliderScale::Linear, -180.0, 180.0, 1.0};
    const FieldSpec size{QStringLiteral("mm"), mmPerMetre, 3, 0.0, 1e4, SliderScale::Linear, 0.5, 100.0, 0.5};
    x_ = addField(tr("x"), length, QStringLiteral("objectX"));
    y_ = addField(tr("y"), length, QStringLiteral("objectY"));
    theta_ = addField(tr("θ"), angle, QStringLiteral("objectTheta"));
    connect(x_, &ValueField::edited, this, [this](double v) { editPose(0, v); });
    connect(y_, &ValueField::edited, this, [this](double v) { editPose(1, v); });
    connect(theta_, &ValueField::edited, this, [this](double v) { editPose(2, v); });

    outlineBox_ = new QGroupBox(tr("Outline"), this);
    outlineBox_->setObjectName(QStringLiteral("outlineBox"));
    // The form holds only label-field rows: Qt 6.4's QFormLayout overruns its row buffer in
    // heightForWidth() when hidden rows share it with a word-wrapped spanning label.
    auto* outlineColumn = new QVBoxLayout(outlineBox_);
    outlineForm_ = new QFormLayout;
    outlineColumn->addLayout(outlineForm_);
    outlineForm_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    outlineForm_->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    kind_ = new QComboBox(outlineBox_);
    wheelOnlyWhenFocused(kind_);
    kind_->setObjectName(QStringLiteral("outlineKind"));
    kind_->addItems({tr("None"), tr("Circle"), tr("Ellipse"), tr("Stadium"), tr("Rounded polygon"), tr("Path")});
    kind_->setToolTip(tr("The object's outline, for drawing, the layout checks and kappa_o from the outline. "
                         "A new kind keeps the size of the old one."));
    outlineForm_->addRow(tr("Kind"), kind_);
    connect(kind_, &QComboBox::activated, this, &ObjectPage::changeKind);
    radius_ = addField(tr("Radius"), size, QStringLiteral("outlineRadius"), outlineForm_);
    semiAxisX_ = addField(tr("Semi-axis x"), size, QStringLiteral("outlineSemiAxisX"), outlineForm_);
    semiAxisY_ = addField(tr("Semi-axis y"), size, QStringLiteral("outlineSemiAxisY"), outlineForm_);
    length_ = addField(tr("Length"), size, QStringLiteral("outlineLength"), outlineForm_);
    length_->setToolTip(tr("Distance between the centres of the two end circles."));
    placementX_ = addField(tr("Centre x"), length, QStringLiteral("outlinePlacementX"), outlineForm_);
    placementY_ = addField(tr("Centre y"), length, QStringLiteral("outlinePlacementY"), outlineForm_);
    placementTheta_ = addField(tr("Turned"), angle, QStringLiteral("outlinePlacementTheta"), outlineForm_);
    placementX_->setToolTip(tr("Where the outline sits in the object frame."));
    placementY_->setToolTip(placementX_->toolTip());
    placementTheta_->setToolTip(placementX_->toolTip());
    connect(radius_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.radius = v; }, radius_); });
    connect(semiAxisX_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.semiAxisX = v; }, semiAxisX_); });
    connect(semiAxisY_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.semiAxisY = v; }, semiAxisY_); });
    connect(length_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.length = v; }, length_); });
    connect(placementX_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.placement.x = v; }, placementX_); });
    connect(placementY_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.placement.y = v; }, placementY_); });
    connect(placementTheta_, &ValueField::edited, this,
            [this](double v) { editShape([v](ObjectShape& s) { s.placement.theta = v; }, placementTheta_); });

    vertices_ = new QTableWidget(0, 2, outlineBox_);
    vertices_->setObjectName(QStringLiteral("outlineVertices"));
    vertices_->setHorizontalHeaderLabels({tr("x (mm)"), tr("y (mm)")});
    vertices_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    vertices_->verticalHeader()->setDefaultSectionSize(vertices_->fontMetrics().height() + 6);
    vertices_->setMinimumHeight(120);
    vertices_->setToolTip(tr("Counter-clockwise vertices in the outline frame; drag them on the canvas too."));
    outlineForm_->addRow(tr("Vertices"), vertices_);
    connect(vertices_, &QTableWidget::cellChanged, this, &ObjectPage::editVertex);
    auto* buttons = new QWidget(outlineBox_);
    auto* row = new QHBoxLayout(buttons);
    row->setContentsMargins(0, 0, 0, 0);
    addVertex_ = new QPushButton(tr("Add vertex"), buttons);
    addVertex_->setObjectName(QStringLiteral("addVertex"));
    addVertex_->setToolTip(tr("Splits the edge after the selected vertex (or the last edge) at its middle."));
    removeVertex_ = new QPushButton(tr("Remove vertex"), buttons);
    removeVertex_->setObjectName(QStringLiteral("removeVertex"));
    row->addWidget(addVertex_);
    row->addWidget(removeVertex_);
    row->addStretch(1);
    outlineForm_->addRow(QString(), buttons);
    connect(addVertex_, &QPushButton::clicked, this, &ObjectPage::addVertex);
    connect(removeVertex_, &QPushButton::clicked, this, &ObjectPage::removeVertex);
    following_ = new QLabel(outlineBox_);
    following_->setWordWrap(true);
    outlineColumn->addWidget(following_);
    outerLayout()->addWidget(outlineBox_);

    buildLoadBox(length);

    buildProjectBox();

    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    outerLayout()->addWidget(summary_);
    outerLayout()->addStretch(1);
}

void ObjectPage::buildLoadBox(const FieldSpec& length)
{
    loadBox_ = new QGroupBox(tr("Loads"), this);
    loadBox_->setObjectName(QStringLiteral("loadBox"));
    auto* loadForm = new QFormLayout(loadBox_);
    loadForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    loadForm->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    // The spin boxes span what a hand carries (the file holds more; the fields keep the panel's width).
    const FieldSpec grams{QStringLiteral("g"), 1e3, 1, -1e4, 1e6, SliderScale::Linear, 0.0, 1000.0, 1.0};
    const FieldSpec accel{QStringLiteral("m/s²"), 1.0, 3, -1e4, 1e4, SliderScale::Linear, -20.0, 20.0, 0.1};
    const FieldSpec newtons{QStringLiteral("N"), 1.0, 3, -1e4, 1e4, SliderScale::Linear, -10.0, 10.0, 0.05};
    const FieldSpec newtonMm{QStringLiteral("N·mm"), 1e3, 1, -1e6, 1e6, SliderScale::Linear, -200.0, 200.0, 1.0};
    mass_ = addField(tr("Mass"), grams, QStringLiteral("loadMass"), loadForm);
    mass_->setToolTip(tr("The object's mass: its weight acts at the centre of mass along gravity. 0: no weight."));
    comX_ = addField(tr("CoM x"), length, QStringLiteral("loadComX"), loadForm);
    comY_ = addField(tr("CoM y"), length, QStringLiteral("loadComY"), loadForm);
    comX_->setToolTip(
        tr("The centre of mass, in the object frame; drag the quartered disc on the canvas too (Shift where it sits "
           "on the object frame)."));
    comY_->setToolTip(comX_->toolTip());
    gravityX_ = addField(tr("Gravity x"), accel, QStringLiteral("loadGravityX"), loadForm);
    gravityY_ = addField(tr("Gravity y"), accel, QStringLiteral("loadGravityY"), loadForm);
    gravityX_->setToolTip(tr("In the base frame; (0, -9.81) m/s² by default."));
    gravityY_->setToolTip(gravityX_->toolTip());
    forceX_ = addField(tr("Force x"), newtons, QStringLiteral("loadForceX"), loadForm);
    forceY_ = addField(tr("Force y"), newtons, QStringLiteral("loadForceY"), loadForm);
    moment_ = addField(tr("Moment"), newtonMm, QStringLiteral("loadMoment"), loadForm);
    forceX_->setToolTip(
        tr("An external force: constant, at the object frame's origin, along the object frame's axes as "
           "drawn, fixed in space while the object moves."));
    forceY_->setToolTip(forceX_->toolTip());
    moment_->setToolTip(tr("An external moment: constant, on the object, counter-clockwise positive."));
    connect(mass_, &ValueField::edited, this,
            [this](double v) { editLoad([v](ObjectLoad& l) { l.mass = v; }, mass_, tr("Edit mass")); });
    connect(comX_, &ValueField::edited, this, [this](double v) {
        editLoad([v](ObjectLoad& l) { l.centreOfMass.x() = v; }, comX_, tr("Move centre of mass"));
    });
    connect(comY_, &ValueField::edited, this, [this](double v) {
        editLoad([v](ObjectLoad& l) { l.centreOfMass.y() = v; }, comY_, tr("Move centre of mass"));
    });
    connect(gravityX_, &ValueField::edited, this,
            [this](double v) { editLoad([v](ObjectLoad& l) { l.gravity.x() = v; }, gravityX_, tr("Edit gravity")); });
    connect(gravityY_, &ValueField::edited, this,
            [this](double v) { editLoad([v](ObjectLoad& l) { l.gravity.y() = v; }, gravityY_, tr("Edit gravity")); });
    connect(forceX_, &ValueField::edited, this, [this](double v) {
        editLoad([v](ObjectLoad& l) { l.externalWrench.x() = v; }, forceX_, tr("Edit external force"));
    });
    connect(forceY_, &ValueField::edited, this, [this](double v) {
        editLoad([v](ObjectLoad& l) { l.externalWrench.y() = v; }, forceY_, tr("Edit external force"));
    });
    connect(moment_, &ValueField::edited, this, [this](double v) {
        editLoad([v](ObjectLoad& l) { l.externalWrench.z() = v; }, moment_, tr("Edit external moment"));
    });
    outerLayout()->addWidget(loadBox_);
}

void ObjectPage::buildProjectBox()
{
    auto* project = new QGroupBox(tr("Project"), this);
    auto* projectForm = new QFormLayout(project);
    projectForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    projectName_ = new QLineEdit(project);
    projectName_->setObjectName(QStringLiteral("projectName"));
    projectName_->setMaxLength(static_cast<int>(GraspLimits::maxNameBytes)); // characters; the bytes are checked too
    projectForm->addRow(tr("Name"), projectName_);
    connect(projectName_, &QLineEdit::editingFinished, this, [this] {
        editTexts(projectName_->text().toStdString(), document_->grasp().description, tr("Rename project"));
    });
    description_ = new QPlainTextEdit(project);
    description_->setObjectName(QStringLiteral("projectDescription"));
    description_->setTabChangesFocus(true);
    description_->setMaximumHeight(description_->fontMetrics().lineSpacing() * 5 + 12);
    description_->setPlaceholderText(tr("What this grasp is for (saved in the file)"));
    description_->installEventFilter(this); // applied when the field loses focus
    projectForm->addRow(tr("Description"), description_);
    outerLayout()->addWidget(project);
}

void ObjectPage::editPose(int component, double value)
{
    const Pose2 before = document_->grasp().objectPose;
    Pose2 after = before;
    (component == 0 ? after.x : component == 1 ? after.y : after.theta) = value;
    accept({}, nullptr);
    document_->undoStack()->push(moveObjectCommand(document_, before, after, serial()).release());
}

bool ObjectPage::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == description_ && event->type() == QEvent::FocusOut) {
        editTexts(document_->grasp().name, description_->toPlainText().toStdString(), tr("Edit description"));
    }
    return PropertyPage::eventFilter(watched, event);
}

void ObjectPage::editTexts(const std::string& name, const std::string& description, const QString& text)
{
    const Grasp& before = document_->grasp();
    if (name == before.name && description == before.description) {
        accept({}, nullptr);
        return;
    }
    Grasp after = before;
    after.name = name;
    after.description = description;
    if (!accept(validateTexts(after), nullptr)) { // longer than a file may hold: keep the document's
        return;
    }
    document_->undoStack()->push(new ReplaceGraspCommand(document_, text, before, after));
}

void ObjectPage::editShape(const std::function<void(ObjectShape&)>& change, ValueField* field, const QString& text)
{
    const ObjectShape before = document_->grasp().objectShape;
    ObjectShape after = before;
    change(after);
    std::vector<GraspProblem> problems = validateObjectShape(after);
    if (problems.empty() && after.kind == OutlineKind::RoundedPolygon && !isSimplePolygon(after.vertices)) {
        problems.push_back({ProblemKind::InvalidValue, "object.outline.vertices",
                            "object.outline.vertices: the polygon would cross itself"});
    }
    if (!accept(problems, field)) {
        return;
    }
    if (!(after == before)) {
        document_->undoStack()->push(editObjectShapeCommand(document_, before, after, serial(), text).release());
    }
}

void ObjectPage::editLoad(const std::function<void(ObjectLoad&)>& change, ValueField* field, const QString& text)
{
    const ObjectLoad before = document_->grasp().load;
    ObjectLoad after = before;
    change(after);
    if (!accept(validateLoad(after), field)) {
        return;
    }
    if (!(after == before)) {
        document_->undoStack()->push(editLoadCommand(document_, before, after, serial(), text).release());
    }
}

void ObjectPage::changeKind(int index)
{
    const Grasp& g = document_->grasp();
    const OutlineKind kind = kindAt[std::clamp(index, 0, kindCount - 1)];
    if (kind == g.objectShape.kind) {
        return;
    }
    // From no outline, sized to touch the contacts.
    const ObjectShape after = outlineOfKindFor(g, kind);
    editShape([&after](ObjectShape& s) { s = after; }, nullptr, tr("Change outline to %1").arg(kind_->itemText(index)));
}

void ObjectPage::editVertex(int row, int column)
{
    if (updatingTable_) {
        return;
    }
    bool ok = false;
    const double mm = vertices_->item(row, column)->text().toDouble(&ok);
    if (!ok || !std::isfinite(mm)) {
        accept({{ProblemKind::InvalidValue, "object.outline.vertices",
                 QStringLiteral("object.outline.vertices[%1]: expected a number in mm, got \"%2\"")
                     .arg(row)
                     .arg(vertices_->item(row, column)->text())
                     .toStdString()}},
               nullptr);
        return;
    }
    editShape(
        [=](ObjectShape& s) {
            if (row < static_cast<int>(s.vertices.size())) {
                s.vertices[static_cast<std::size_t>(row)][column] = fromMm(mm);
            }
        },
        nullptr, tr("Move outline vertex"));
}

void ObjectPage::addVertex()
{
    const int n = static_cast<int>(document_->grasp().objectShape.vertices.size());
    const int current = vertices_->currentRow();
    const int after = current >= 0 && current < n ? current : n - 1;
    editShape(
        [after](ObjectShape& s) {
            const std::size_t k = static_cast<std::size_t>(after);
            const Eigen::Vector2d mid = 0.5 * (s.vertices[k] + s.vertices[(k + 1) % s.vertices.size()]);
            s.vertices.insert(s.vertices.begin() + after + 1, mid);
        },
        nullptr, tr("Add outline vertex"));
}

void ObjectPage::removeVertex()
{
    const int n = static_cast<int>(document_->grasp().objectShape.vertices.size());
    const int current = vertices_->currentRow();
    const int k = current >= 0 && current < n ? current : n - 1;
    editShape([k](ObjectShape& s) { s.vertices.erase(s.vertices.begin() + k); }, nullptr, tr("Remove outline vertex"));
}

void ObjectPage::refresh()
{
    const Grasp& g = document_->grasp();
    x_->setValue(g.objectPose.x);
    y_->setValue(g.objectPose.y);
    theta_->setValue(g.objectPose.theta);

    if (!projectName_->hasFocus()) {
        projectName_->setText(QString::fromStdString(g.name));
    }
    if (!description_->hasFocus() && description_->toPlainText().toStdString() != g.description) {
        description_->setPlainText(QString::fromStdString(g.description));
    }

    const ObjectLoad& load = g.load;
    mass_->setValue(load.mass);
    comX_->setValue(load.centreOfMass.x());
    comY_->setValue(load.centreOfMass.y());
    gravityX_->setValue(load.gravity.x());
    gravityY_->setValue(load.gravity.y());
    forceX_->setValue(load.externalWrench.x());
    forceY_->setValue(load.externalWrench.y());
    moment_->setValue(load.externalWrench.z());

    const ObjectShape& s = g.objectShape;
    kind_->setCurrentIndex(indexOf(s.kind));
    const bool any = s.kind != OutlineKind::None;
    const bool polygon = s.kind == OutlineKind::RoundedPolygon;
    outlineForm_->setRowVisible(radius_, s.kind == OutlineKind::Circle || s.kind == OutlineKind::Stadium || polygon);
    outlineForm_->labelForField(radius_)->setProperty("text", polygon                          ? tr("Corner radius")
                                                              : s.kind == OutlineKind::Stadium ? tr("End radius")
                                                                                               : tr("Radius"));
    outlineForm_->setRowVisible(semiAxisX_, s.kind == OutlineKind::Ellipse);
    outlineForm_->setRowVisible(semiAxisY_, s.kind == OutlineKind::Ellipse);
    outlineForm_->setRowVisible(length_, s.kind == OutlineKind::Stadium);
    outlineForm_->setRowVisible(placementX_, any);
    outlineForm_->setRowVisible(placementY_, any);
    outlineForm_->setRowVisible(placementTheta_, any);
    outlineForm_->setRowVisible(vertices_, polygon);
    outlineForm_->setRowVisible(addVertex_->parentWidget(), polygon);
    radius_->setValue(s.radius);
    semiAxisX_->setValue(s.semiAxisX);
    semiAxisY_->setValue(s.semiAxisY);
    length_->setValue(s.length);
    placementX_->setValue(s.placement.x);
    placementY_->setValue(s.placement.y);
    placementTheta_->setValue(s.placement.theta);
    updatingTable_ = true;
    vertices_->setRowCount(static_cast<int>(s.vertices.size()));
    QStringList rows; // numbered from 0, as object.outline.vertices[k] in the file and in messages
    for (int k = 0; k < static_cast<int>(s.vertices.size()); ++k) {
        rows << QString::number(k);
    }
    vertices_->setVerticalHeaderLabels(rows);
    for (int k = 0; k < static_cast<int>(s.vertices.size()); ++k) {
        for (int c = 0; c < 2; ++c) {
            const QString text = QString::number(toMm(s.vertices[static_cast<std::size_t>(k)][c]), 'g', 10);
            QTableWidgetItem* item = vertices_->item(k, c);
            if (item == nullptr) {
                vertices_->setItem(k, c, new QTableWidgetItem(text));
            } else if (item->text() != text) {
                item->setText(text);
            }
        }
    }
    updatingTable_ = false;
    addVertex_->setEnabled(polygon && s.vertices.size() < 256);
    removeVertex_->setEnabled(polygon && s.vertices.size() > 3);

    int joints = 0;
    int contacts = 0;
    int following = 0;
    auto count = [&](const std::vector<Contact>& cs) {
        contacts += static_cast<int>(cs.size());
        for (const Contact& c : cs) {
            following += c.kappaObjectFromOutline ? 1 : 0;
        }
    };
    for (const Finger& f : g.fingers) {
        joints += static_cast<int>(f.joints.size());
        count(f.baseContacts);
        for (const Joint& j : f.joints) {
            count(j.link.contacts);
        }
    }
    following_->setText(any ? tr("%1 of %2 contact(s) take kappa_o from the outline. Drag the handles on the "
                                 "canvas to resize or reshape it.")
                                  .arg(following)
                                  .arg(contacts)
                            : tr("No outline: the layout checks and kappa_o from the outline need one."));
    summary_->setText(tr("<p>%1 finger(s), %2 joint(s), %3 contact(s).</p><p style='color:gray'>"
                         "H<sup>fs</sup> is expressed in this frame; moving it changes the rotational terms. "
                         "Click a finger, link or contact on the canvas to edit it.</p>")
                          .arg(g.fingers.size())
                          .arg(joints)
                          .arg(contacts));
}

} // namespace prehensile::widgets
