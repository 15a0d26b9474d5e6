#include "commands/CloseHandCommand.h"

#include "collision/CloseHand.h"
#include "document/GraspDocument.h"

#include <QStringList>

namespace prehensile::widgets {

CloseHandCommand::CloseHandCommand(GraspDocument* document, const Grasp& before, const Grasp& after)
    : ReplaceGraspCommand(document, QObject::tr("Close hand"), before, after)
{
}

std::unique_ptr<CloseHandCommand> CloseHandCommand::create(GraspDocument* document, double squeeze, QString* why)
{
    const Grasp& g = document->grasp();
    CloseHandOptions options;
    options.squeeze = squeeze;
    const CloseHandResult r = closeHand(g, options);
    if (!r.ok()) {
        if (why != nullptr) {
            QStringList lines;
            for (const std::string& p : r.problems) {
                lines << QString::fromStdString(p);
            }
            *why = QObject::tr("The hand does not close onto the object:\n%1").arg(lines.join(QLatin1Char('\n')));
        }
        return nullptr;
    }
    if (*r.grasp == g) {
        if (why != nullptr) {
            *why = QObject::tr("The hand is closed already.");
        }
        return nullptr;
    }
    return std::unique_ptr<CloseHandCommand>(new CloseHandCommand(document, g, *r.grasp));
}

} // namespace prehensile::widgets
