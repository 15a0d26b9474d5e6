#include "panels/PropertiesPanel.h"

#include "presentation/AnalysisFormat.h"

#include "document/GraspDocument.h"
#include "panels/ContactPage.h"
#include "panels/FingerPage.h"
#include "panels/JointPage.h"
#include "panels/ObjectPage.h"

#include <QLabel>
#include <QScrollArea>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace prehensile::widgets {

PropertiesPanel::PropertiesPanel(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), stack_(new QStackedWidget), objectPage_(new ObjectPage(document)),
      fingerPage_(new FingerPage(document)), jointPage_(new JointPage(document)),
      contactPage_(new ContactPage(document)), message_(new QLabel)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(stack_);
    layout->addWidget(scroll, 1);
    message_->setObjectName(QStringLiteral("propertyMessage"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setStyleSheet(QStringLiteral("QLabel { color: white; background: %1; padding: 6px 8px; }")
                                .arg(AnalysisFormat::verdictColour(Verdict::Unstable).darker(110).name()));
    message_->setVisible(false);
    layout->addWidget(message_);

    for (PropertyPage* page :
         std::initializer_list<PropertyPage*>{objectPage_, fingerPage_, jointPage_, contactPage_}) {
        stack_->addWidget(page);
        connect(page, &PropertyPage::rejected, this, &PropertiesPanel::showMessage);
        connect(page, &PropertyPage::accepted, this, [this] { showMessage({}); });
    }
    connect(document_, &GraspDocument::selectionChanged, this, &PropertiesPanel::showSelection);
    connect(document_, &GraspDocument::structureChanged, this, &PropertiesPanel::showSelection);
    connect(document_, &GraspDocument::graspChanged, this, [this] {
        // A refused value changes nothing; any change after it (an undo, a drag, another field)
        // leaves the refusal behind, so its banner and red outline go.
        currentPage()->clearErrors();
        showMessage({});
        currentPage()->refresh();
    });
    showSelection();
}

PropertyPage* PropertiesPanel::currentPage() const
{
    return static_cast<PropertyPage*>(stack_->currentWidget());
}

QString PropertiesPanel::message() const
{
    return message_->isHidden() ? QString() : message_->text();
}

void PropertiesPanel::showMessage(const QString& message)
{
    message_->setText(message);
    message_->setVisible(!message.isEmpty());
    if (!message.isEmpty()) {
        emit rejected(message);
    }
}

void PropertiesPanel::showSelection()
{
    const GraspRef ref = document_->selection();
    PropertyPage* page = objectPage_;
    switch (ref.kind) {
    case RefKind::None:
    case RefKind::Object:
    case RefKind::OutlineHandle:
    case RefKind::CentreOfMass:
        break;
    case RefKind::Finger:
        page = fingerPage_;
        break;
    case RefKind::Joint:
    case RefKind::LinkEnd:
        page = jointPage_;
        break;
    case RefKind::Contact:
        page = contactPage_;
        break;
    }
    showMessage({});
    stack_->setCurrentWidget(page);
    page->setTarget(ref);
}

} // namespace prehensile::widgets
