#include "commands/ActuateCommand.h"

#include "collision/Actuate.h"
#include "document/GraspDocument.h"

#include <QStringList>
#include <cmath>

namespace prehensile::widgets {

namespace {

/// The postures agree to rounding (1e-12 rad or m) and every link keeps its number of contacts.
bool actuatedAlready(const Grasp& a, const Grasp& b)
{
    for (std::size_t f = 0; f < a.fingers.size() && f < b.fingers.size(); ++f) {
        for (std::size_t j = 0; j < a.fingers[f].joints.size() && j < b.fingers[f].joints.size(); ++j) {
            const Joint& x = a.fingers[f].joints[j];
            const Joint& y = b.fingers[f].joints[j];
            if (!(std::abs(x.initialValue - y.initialValue) <= 1e-12) ||
                x.link.contacts.size() != y.link.contacts.size()) {
                return false;
            }
        }
    }
    return a.fingers.size() == b.fingers.size();
}

} // namespace

ActuateCommand::ActuateCommand(GraspDocument* document, const Grasp& before, const Grasp& after)
    : ReplaceGraspCommand(document, QObject::tr("Actuate"), before, after)
{
}

std::unique_ptr<ActuateCommand> ActuateCommand::create(GraspDocument* document, QString* why, QString* summary)
{
    const Grasp& g = document->grasp();
    const ActuateResult r = actuate(g);
    if (!r.ok()) {
        QStringList lines;
        for (const std::string& p : r.problems) {
            lines << QString::fromStdString(p);
        }
        if (why != nullptr) {
            *why = QObject::tr("The fingers do not close under their tendons:\n%1").arg(lines.join(QLatin1Char('\n')));
        }
        return nullptr;
    }
    QStringList joints;
    for (const std::string& line : describeActuation(*r.grasp, r)) {
        joints << QString::fromStdString(line);
    }
    if (summary != nullptr) {
        *summary = joints.join(QStringLiteral("; "));
        if (r.ejection) {
            *summary = QString::fromStdString(r.ejection->message) + QStringLiteral("; ") + *summary;
        }
    }
    if (actuatedAlready(*r.grasp, g)) {
        if (why != nullptr) {
            *why = QObject::tr("The fingers are closed under their tendons already.");
        }
        return nullptr;
    }
    return std::unique_ptr<ActuateCommand>(new ActuateCommand(document, g, *r.grasp));
}

} // namespace prehensile::widgets
