#include "document/GraspRefPath.h"

#include <regex>

namespace prehensile::widgets {

GraspRef parseRefPath(const std::string& path)
{
    if (path == "object") {
        return GraspRef::object();
    }
    static const std::regex handle(R"(^outline\.handles\[(\d{1,4})\]$)");
    static const std::regex part(
        R"(^fingers\[(\d{1,4})\](?:\.joints\[(\d{1,4})\](\.end)?)?(?:\.contacts\[(\d{1,4})\])?$)");
    std::smatch m;
    if (std::regex_match(path, m, handle)) {
        return GraspRef::outlineHandle(std::stoi(m[1].str()));
    }
    if (!std::regex_match(path, m, part)) {
        return {};
    }
    const int f = std::stoi(m[1].str());
    const int j = m[2].matched ? std::stoi(m[2].str()) : -1;
    const bool end = m[3].matched;
    if (m[4].matched) {
        return end ? GraspRef{} : GraspRef::contactRef(f, j, std::stoi(m[4].str()));
    }
    if (end) {
        return GraspRef::linkEnd(f, j);
    }
    return j >= 0 ? GraspRef::jointRef(f, j) : GraspRef::fingerRef(f);
}

std::string refPath(const GraspRef& ref)
{
    const std::string finger = "fingers[" + std::to_string(ref.finger) + "]";
    const std::string joint = finger + ".joints[" + std::to_string(ref.joint) + "]";
    switch (ref.kind) {
    case RefKind::None:
        return {};
    case RefKind::Object:
        return "object";
    case RefKind::OutlineHandle:
        return "outline.handles[" + std::to_string(ref.handle) + "]";
    case RefKind::Finger:
        return finger;
    case RefKind::Joint:
        return joint;
    case RefKind::LinkEnd:
        return joint + ".end";
    case RefKind::Contact:
        return (ref.joint < 0 ? finger : joint) + ".contacts[" + std::to_string(ref.contact) + "]";
    }
    return {};
}

} // namespace prehensile::widgets
