#pragma once

#include "document/GraspRef.h"
#include "panels/ValueField.h"

#include <QWidget>
#include <string>
#include <vector>

class QFormLayout;
class QLabel;
class QVBoxLayout;

namespace prehensile {
struct GraspProblem;
}

namespace prehensile::widgets {

class GraspDocument;

/// One page of the property editor (object, finger, joint, contact). Subclasses build their
/// fields with addField(), show the document in refresh() and push commands on edits. A value
/// the core refuses is not pushed: the field is marked and rejected() carries the core's message.
class PropertyPage : public QWidget {
    Q_OBJECT
public:
    PropertyPage(GraspDocument* document, const QString& title, QWidget* parent = nullptr);

    void setTarget(const GraspRef& ref);
    const GraspRef& target() const { return target_; }
    virtual void refresh() = 0;
    /// Message of the last refused value ("" when the last edit was accepted).
    QString lastError() const { return lastError_; }
    /// Takes the refusal marks off every field.
    void clearErrors();

signals:
    void rejected(const QString& message);
    void accepted();

protected:
    /// A field in the page's form, or in `into` (a form of a section of the page).
    ValueField* addField(const QString& label, const FieldSpec& spec, const QString& objectName,
                         QFormLayout* into = nullptr);
    void addRow(const QString& label, QWidget* widget);
    QVBoxLayout* outerLayout() const { return outer_; }
    QFormLayout* form() const { return form_; }
    /// The serial edits should push with: the open slider gesture's, or 0 (no merge).
    int serial() const { return gestureSerial_; }
    /// Shows the core's problems at `field`; returns true when there were none.
    bool accept(const std::vector<GraspProblem>& problems, ValueField* field);

    GraspDocument* document_;
    GraspRef target_;

private:
    QVBoxLayout* outer_;
    QLabel* subtitle_;
    QFormLayout* form_;
    std::vector<ValueField*> fields_;
    int gestureSerial_ = 0;
    QString lastError_;
};

} // namespace prehensile::widgets
