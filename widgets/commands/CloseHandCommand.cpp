#include "commands/CloseHandCommand.h"

#include "collision/CloseHand.h"
#include "document/GraspDocument.h"

#include <QStringList>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

namespace {

/// Closing changed nothing but rounding: every joint, contact parameter and force within 1e-12
/// (m, rad, relative for forces and curvatures).
bool closedAlready(const Grasp& closed, const Grasp& g)
{
    if (closed.fingers.size() != g.fingers.size()) {
        return false;
    }
    const auto near = [](double a, double b, double scale) { return std::abs(a - b) <= 1e-12 * scale; };
    const auto sameContact = [&](const Contact& a, const Contact& b) {
        return a.side == b.side && near(a.position, b.position, 1.0) && near(a.surfaceOffset, b.surfaceOffset, 1.0) &&
               near(a.normalTilt, b.normalTilt, 1.0) &&
               near(a.kappaObject, b.kappaObject, std::max(1.0, std::abs(b.kappaObject))) &&
               near(a.normalForce, b.normalForce, std::max(1.0, std::abs(b.normalForce)));
    };
    for (std::size_t f = 0; f < g.fingers.size(); ++f) {
        const Finger& a = closed.fingers[f];
        const Finger& b = g.fingers[f];
        if (a.joints.size() != b.joints.size() || a.baseContacts.size() != b.baseContacts.size()) {
            return false;
        }
        for (std::size_t c = 0; c < b.baseContacts.size(); ++c) {
            if (!sameContact(a.baseContacts[c], b.baseContacts[c])) {
                return false;
            }
        }
        for (std::size_t j = 0; j < b.joints.size(); ++j) {
            const Link& la = a.joints[j].link;
            const Link& lb = b.joints[j].link;
            if (!near(a.joints[j].initialValue, b.joints[j].initialValue, 1.0) ||
                la.contacts.size() != lb.contacts.size()) {
                return false;
            }
            for (std::size_t c = 0; c < lb.contacts.size(); ++c) {
                if (!sameContact(la.contacts[c], lb.contacts[c])) {
                    return false;
                }
            }
        }
    }
    return true;
}

} // namespace

CloseHandCommand::CloseHandCommand(GraspDocument* document, const Grasp& before, const Grasp& after)
    : ReplaceGraspCommand(document, QObject::tr("Close hand"), before, after)
{
}

std::unique_ptr<CloseHandCommand> CloseHandCommand::create(GraspDocument* document, double squeeze, QString* why,
                                                           QString* explanation)
{
    const Grasp& g = document->grasp();
    CloseHandOptions options;
    options.squeeze = squeeze;
    const CloseHandResult r = closeHand(g, options);
    QStringList stops;
    for (const ClosedJoint& j : r.joints) {
        stops << QString::fromStdString(j.explanation);
    }
    if (explanation != nullptr) {
        *explanation = stops.join(QStringLiteral("; "));
    }
    if (!r.ok()) {
        if (why != nullptr) {
            QStringList lines;
            for (const std::string& p : r.problems) {
                lines << QString::fromStdString(p);
            }
            *why = QObject::tr("The hand does not close onto the object:\n%1").arg(lines.join(QLatin1Char('\n')));
            if (!stops.empty()) {
                *why += QObject::tr("\n\nWhat stopped each joint:\n%1").arg(stops.join(QLatin1Char('\n')));
            }
        }
        return nullptr;
    }
    if (closedAlready(*r.grasp, g)) {
        if (why != nullptr) {
            *why = QObject::tr("The hand is closed already.");
        }
        return nullptr;
    }
    return std::unique_ptr<CloseHandCommand>(new CloseHandCommand(document, g, *r.grasp));
}

} // namespace prehensile::widgets
