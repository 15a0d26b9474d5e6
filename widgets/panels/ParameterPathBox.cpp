#include "panels/ParameterPathBox.h"

#include "mechanics/SensitivityRanking.h"
#include "model/Grasp.h"

#include <QLineEdit>

namespace prehensile::widgets {

ParameterPathBox::ParameterPathBox(QWidget* parent) : QComboBox(parent)
{
    setEditable(true);
    setInsertPolicy(QComboBox::NoInsert);
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    // The words start with the finger: the start says which one, so a long label is cut at its end.
    lineEdit()->setCursorPosition(0);
    connect(this, &QComboBox::currentTextChanged, this, [this] {
        lineEdit()->setCursorPosition(0);
        showPathTip();
    });
}

void ParameterPathBox::setPaths(const QStringList& paths, const Grasp& grasp, bool keep)
{
    const QString current = path();
    const QSignalBlocker quiet(this);
    clear();
    for (const QString& p : paths) {
        const QString label = QString::fromStdString(parameterPathLabel(p.toStdString(), grasp));
        addItem(label, p);
        setItemData(count() - 1, p, Qt::ToolTipRole);
    }
    const int at = keep && !current.isEmpty() ? findData(current) : -1;
    setCurrentIndex(at >= 0 ? at : count() > 0 ? 0 : -1);
    lineEdit()->setCursorPosition(0);
    showPathTip();
}

QString ParameterPathBox::path() const
{
    const QString text = currentText().trimmed();
    const int at = findText(text, Qt::MatchExactly);
    return at >= 0 ? itemData(at).toString() : text;
}

void ParameterPathBox::setPath(const QString& path, const Grasp& grasp)
{
    int at = findData(path);
    if (at < 0) {
        insertItem(0, QString::fromStdString(parameterPathLabel(path.toStdString(), grasp)), path);
        setItemData(0, path, Qt::ToolTipRole);
        at = 0;
    }
    setCurrentIndex(at);
    setEditText(itemText(at));
    lineEdit()->setCursorPosition(0);
    showPathTip();
}

QStringList ParameterPathBox::paths() const
{
    QStringList out;
    for (int k = 0; k < count(); ++k) {
        out << itemData(k).toString();
    }
    return out;
}

void ParameterPathBox::showPathTip()
{
    setToolTip(path());
}

} // namespace prehensile::widgets
