#pragma once

#include <QComboBox>
#include <QStringList>

namespace prehensile {
struct Grasp;
}

namespace prehensile::widgets {

/// A parameter chosen by its words, as the Sensitivities table names it (parameterPathLabel:
/// "right, link 2: κ_o"), with its project-file path as the item's data and the tooltip. Editable:
/// a path typed in is taken as it is, so any parameter the core resolves can be chosen.
class ParameterPathBox : public QComboBox {
    Q_OBJECT
public:
    explicit ParameterPathBox(QWidget* parent = nullptr);

    /// Lists `paths` by their words in `grasp`; the current path stays current when `keep` and it
    /// is still listed.
    void setPaths(const QStringList& paths, const Grasp& grasp, bool keep = true);
    /// The path of the current choice: the listed item's, or the text typed in.
    QString path() const;
    /// Makes `path` current, listing it first when it is not listed.
    void setPath(const QString& path, const Grasp& grasp);
    /// The listed paths, in order.
    QStringList paths() const;

private:
    void showPathTip();
};

} // namespace prehensile::widgets
