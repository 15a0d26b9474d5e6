#pragma once

#include <QWidget>

class QLabel;
class QStackedWidget;

namespace prehensile::widgets {

class ContactPage;
class FingerPage;
class GraspDocument;
class JointPage;
class ObjectPage;
class PropertyPage;

/// The property editor: the page for the selection (object frame when nothing is selected) and,
/// under it, the core's message when a value was refused.
class PropertiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(GraspDocument* document, QWidget* parent = nullptr);

    PropertyPage* currentPage() const;
    /// The message shown for the last refused value ("" when none).
    QString message() const;

signals:
    void rejected(const QString& message);

private:
    void showSelection();
    void showMessage(const QString& message);

    GraspDocument* document_;
    QStackedWidget* stack_;
    ObjectPage* objectPage_;
    FingerPage* fingerPage_;
    JointPage* jointPage_;
    ContactPage* contactPage_;
    QLabel* message_;
};

} // namespace prehensile::widgets
