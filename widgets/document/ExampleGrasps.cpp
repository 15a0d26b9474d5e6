#include "document/ExampleGrasps.h"

#include "collision/CloseHand.h"
#include "model/PaperExample.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <numbers>

namespace prehensile::widgets {

Contact ExampleGrasps::defaultContact(double position, double surfaceOffset, Side side)
{
    Contact c;
    c.position = position;
    c.side = side;
    c.surfaceOffset = surfaceOffset;
    c.kappaObject = 100.0;
    c.kappaFinger = 200.0;
    c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
    c.normalForce = 2.0;
    return c;
}

Joint ExampleGrasps::defaultJoint(double length)
{
    Joint j;
    j.type = JointType::Revolute;
    j.stiffness = 10.0;
    j.link.length = length;
    j.link.thickness = 0.008;
    return j;
}

Finger ExampleGrasps::defaultFinger(const std::string& name, const Pose2& base)
{
    Finger f;
    f.name = name;
    f.base = base;
    for (int k = 0; k < 2; ++k) {
        Joint j = defaultJoint(0.030);
        j.initialValue = k == 0 ? std::numbers::pi / 2.0 : 0.0;
        j.link.contacts.push_back(defaultContact(0.015, 0.005, Side::Left));
        f.joints.push_back(j);
    }
    return f;
}

Grasp ExampleGrasps::newGrasp()
{
    Grasp g = paperExample();
    g.name = "untitled";
    g.description.clear();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.kappaObjectFromOutline = true;
            }
        }
    }
    const CloseHandResult closed = closeHand(g);
    return closed.ok() ? *closed.grasp : g;
}

Grasp ExampleGrasps::paperExample()
{
    return prehensile::paperExample(); // one definition, in the core
}

QString ExampleGrasps::projectsDirectory()
{
    // Relative to the executable only (no path of the source tree is built in): an installed
    // bin/prehensile finds ../share/prehensile/projects, the build tree's app/gui/prehensile (and a
    // test two or three folders down) ../../share/prehensile/projects; PREHENSILE_PROJECTS overrides.
    const QString exe = QCoreApplication::applicationDirPath();
    const QString data = QStringLiteral(PREHENSILE_DATA_SUBDIR "/projects");
    QStringList candidates;
    if (const QString asked = qEnvironmentVariable("PREHENSILE_PROJECTS"); !asked.isEmpty()) {
        candidates << asked;
    }
    candidates << exe + QStringLiteral("/../") + data << exe + QStringLiteral("/../../") + data
               << exe + QStringLiteral("/../../../") + data << exe + QStringLiteral("/projects");
    for (const QString& dir : candidates) {
        if (QFileInfo(dir + QStringLiteral("/paper-example.grasp.json")).exists()) {
            return QDir(dir).canonicalPath();
        }
    }
    for (const QString& dir : candidates) {
        if (QFileInfo(dir).isDir()) {
            return QDir(dir).canonicalPath();
        }
    }
    return QDir(candidates.front()).absolutePath();
}

} // namespace prehensile::widgets
