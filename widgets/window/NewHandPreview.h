#pragma once

#include "model/Grasp.h"

#include <QWidget>
#include <optional>

namespace prehensile::widgets {

/// A small drawing of a grasp for File > New Hand: the palm plate, the links as boxes, the
/// object's outline and the contact points, fitted to the widget. Draws only; computes nothing.
class NewHandPreview : public QWidget {
    Q_OBJECT
public:
    explicit NewHandPreview(QWidget* parent = nullptr);
    void setGrasp(const std::optional<Grasp>& grasp);
    QSize sizeHint() const override { return {320, 320}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::optional<Grasp> grasp_;
};

} // namespace prehensile::widgets
