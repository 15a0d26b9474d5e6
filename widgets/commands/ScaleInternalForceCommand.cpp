#include "commands/ScaleInternalForceCommand.h"

#include "document/GraspDocument.h"
#include "equilibrium/ForceBalance.h"

namespace prehensile::widgets {

ScaleInternalForceCommand::ScaleInternalForceCommand(GraspDocument* document, const Grasp& before, const Grasp& after,
                                                     double factor)
    : ReplaceGraspCommand(document, QObject::tr("Scale internal force × %1").arg(factor, 0, 'g', 3), before, after)
{
}

std::unique_ptr<ScaleInternalForceCommand> ScaleInternalForceCommand::create(GraspDocument* document, double factor,
                                                                             QString* why)
{
    const Grasp& g = document->grasp();
    ScaledForces scaled;
    try {
        scaled = scaleInternalForce(g, factor);
    } catch (const std::exception& e) {
        if (why != nullptr) {
            *why = QString::fromUtf8(e.what());
        }
        return nullptr;
    }
    if (!scaled.grasp) {
        if (why != nullptr) {
            *why = QString::fromStdString(scaled.message);
        }
        return nullptr;
    }
    if (*scaled.grasp == g) {
        if (why != nullptr) {
            *why = QObject::tr("Nothing to scale: the contacts carry no internal force.");
        }
        return nullptr;
    }
    return std::unique_ptr<ScaleInternalForceCommand>(
        new ScaleInternalForceCommand(document, g, *scaled.grasp, factor));
}

} // namespace prehensile::widgets
