#include "commands/BalanceForcesCommand.h"

#include "document/GraspDocument.h"
#include "equilibrium/ForceBalance.h"

namespace prehensile::widgets {

BalanceForcesCommand::BalanceForcesCommand(GraspDocument* document, const Grasp& before, const Grasp& after)
    : ReplaceGraspCommand(document, QObject::tr("Balance forces"), before, after)
{
}

std::unique_ptr<BalanceForcesCommand> BalanceForcesCommand::create(GraspDocument* document, double minimumForce,
                                                                   QString* why)
{
    const Grasp& g = document->grasp();
    ForceBalance balance;
    try {
        balance = balanceForces(g, BalanceOptions{.minimumForce = minimumForce});
    } catch (const std::exception& e) {
        if (why != nullptr) {
            *why = QString::fromUtf8(e.what());
        }
        return nullptr;
    }
    if (!balance.balanced || !balance.grasp) {
        if (why != nullptr) {
            *why = QObject::tr("No balanced forces: %1").arg(QString::fromStdString(balance.error));
        }
        return nullptr;
    }
    if (*balance.grasp == g) {
        if (why != nullptr) {
            *why = QObject::tr("The forces are already balanced.");
        }
        return nullptr;
    }
    return std::unique_ptr<BalanceForcesCommand>(new BalanceForcesCommand(document, g, *balance.grasp));
}

} // namespace prehensile::widgets
