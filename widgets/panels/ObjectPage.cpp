#include "panels/ObjectPage.h"

#include "commands/MoveObjectCommand.h"
#include "document/GraspDocument.h"
#include "document/Units.h"

#include <QLabel>
#include <QUndoStack>
#include <QVBoxLayout>

namespace prehensile::widgets {

ObjectPage::ObjectPage(GraspDocument* document, QWidget* parent) : PropertyPage(document, tr("Object frame"), parent)
{
    const FieldSpec length{QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, -100.0, 100.0, 0.5};
    x_ = addField(tr("x"), length, QStringLiteral("objectX"));
    y_ = addField(tr("y"), length, QStringLiteral("objectY"));
    theta_ =
        addField(tr("θ"), {QStringLiteral("°"), degPerRad, 2, -3600.0, 3600.0, SliderScale::Linear, -180.0, 180.0, 1.0},
                 QStringLiteral("objectTheta"));
    connect(x_, &ValueField::edited, this, [this](double v) { editPose(0, v); });
    connect(y_, &ValueField::edited, this, [this](double v) { editPose(1, v); });
    connect(theta_, &ValueField::edited, this, [this](double v) { editPose(2, v); });
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    outerLayout()->addWidget(summary_);
    outerLayout()->addStretch(1);
}

void ObjectPage::editPose(int component, double value)
{
    const Pose2 before = document_->grasp().objectPose;
    Pose2 after = before;
    (component == 0 ? after.x : component == 1 ? after.y : after.theta) = value;
    accept({}, nullptr);
    document_->undoStack()->push(new MoveObjectCommand(document_, before, after, serial()));
}

void ObjectPage::refresh()
{
    const Grasp& g = document_->grasp();
    x_->setValue(g.objectPose.x);
    y_->setValue(g.objectPose.y);
    theta_->setValue(g.objectPose.theta);
    int joints = 0;
    int contacts = 0;
    for (const Finger& f : g.fingers) {
        joints += static_cast<int>(f.joints.size());
        contacts += static_cast<int>(f.baseContacts.size());
        for (const Joint& j : f.joints) {
            contacts += static_cast<int>(j.link.contacts.size());
        }
    }
    summary_->setText(tr("<p><b>%1</b></p><p>%2 finger(s), %3 joint(s), %4 contact(s).</p><p style='color:gray'>"
                         "H<sup>fs</sup> is expressed in this frame; moving it changes the rotational terms. "
                         "Click a finger, link or contact on the canvas to edit it.</p>")
                          .arg(QString::fromStdString(g.name).toHtmlEscaped())
                          .arg(g.fingers.size())
                          .arg(joints)
                          .arg(contacts));
}

} // namespace prehensile::widgets
