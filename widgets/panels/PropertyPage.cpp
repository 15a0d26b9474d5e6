#include "panels/PropertyPage.h"

#include "document/GraspDocument.h"
#include "model/Validation.h"
#include "presentation/AnalysisFormat.h"

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace prehensile::widgets {

PropertyPage::PropertyPage(GraspDocument* document, const QString& title, QWidget* parent)
    : QWidget(parent), document_(document), outer_(new QVBoxLayout(this)), form_(new QFormLayout)
{
    outer_->setContentsMargins(8, 8, 8, 8);
    auto* heading = new QLabel(title, this);
    QFont font = heading->font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 1.1);
    heading->setFont(font);
    outer_->addWidget(heading);
    subtitle_ = new QLabel(this);
    subtitle_->setObjectName(QStringLiteral("pageSubtitle"));
    subtitle_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPalette muted = subtitle_->palette();
    muted.setColor(QPalette::WindowText, muted.color(QPalette::PlaceholderText));
    subtitle_->setPalette(muted);
    outer_->addWidget(subtitle_);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form_->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    form_->setHorizontalSpacing(10);
    form_->setVerticalSpacing(6);
    outer_->addLayout(form_);
}

void PropertyPage::setTarget(const GraspRef& ref)
{
    target_ = ref;
    // Where the selection is, named as in the project file and by the finger's name.
    QString where;
    if (ref.finger >= 0 && document_->isValidRef(ref)) {
        const std::string& name = document_->grasp().fingers.at(ref.finger).name;
        if (ref.kind == RefKind::Contact) {
            where = QString::fromStdString(contactPath(ref.finger, ref.joint, ref.contact));
        } else if (ref.joint >= 0) {
            where = QString::fromStdString(jointPath(ref.finger, ref.joint));
        } else {
            where = QString::fromStdString(fingerPath(ref.finger));
        }
        if (!name.empty()) {
            where += QStringLiteral("  ·  ") + QString::fromStdString(name);
        }
    }
    subtitle_->setText(where);
    subtitle_->setVisible(!where.isEmpty());
    clearErrors();
    refresh();
}

ValueField* PropertyPage::addField(const QString& label, const FieldSpec& spec, const QString& objectName,
                                   QFormLayout* into)
{
    auto* field = new ValueField(spec, this);
    field->setObjectName(objectName);
    connect(field, &ValueField::gestureStarted, this, [this] { gestureSerial_ = document_->nextGestureSerial(); });
    connect(field, &ValueField::gestureFinished, this, [this] { gestureSerial_ = 0; });
    (into != nullptr ? into : form_)->addRow(label, field);
    fields_.push_back(field);
    return field;
}

void PropertyPage::addRow(const QString& label, QWidget* widget)
{
    form_->addRow(label, widget);
}

bool PropertyPage::accept(const std::vector<GraspProblem>& problems, ValueField* field)
{
    clearErrors();
    if (problems.empty()) {
        lastError_.clear();
        emit accepted();
        return true;
    }
    QStringList lines;
    for (const GraspProblem& p : problems) {
        // The core says it in SI; the field was typed in its display unit (-5 mm, not -0.005 m).
        const QString message = QString::fromStdString(p.message);
        lines << AnalysisFormat::roundNumbers(
            field != nullptr ? AnalysisFormat::inDisplayUnits(message, field->spec().unit, field->spec().displayPerSi)
                             : message);
    }
    lastError_ = lines.join(QLatin1Char('\n'));
    if (field != nullptr) {
        field->setError(lastError_);
    }
    refresh(); // the field shows the document's value again
    emit rejected(lastError_);
    return false;
}

void PropertyPage::clearErrors()
{
    lastError_.clear();
    for (ValueField* f : fields_) {
        f->setError({});
    }
}

} // namespace prehensile::widgets
