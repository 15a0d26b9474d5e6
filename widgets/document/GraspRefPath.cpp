#include "document/GraspRefPath.h"

#include "model/PartPath.h"

namespace prehensile::widgets {

GraspRef parseRefPath(const std::string& path)
{
    const std::optional<PartAddress> part = parsePartPath(path);
    if (!part) {
        return {};
    }
    using Kind = PartAddress::Kind;
    switch (part->kind) {
    case Kind::Object:
        return GraspRef::object();
    case Kind::OutlineHandle:
        return GraspRef::outlineHandle(part->handle);
    case Kind::CentreOfMass:
        return GraspRef::centreOfMass();
    case Kind::Finger:
        return GraspRef::fingerRef(part->finger);
    case Kind::Joint:
        return GraspRef::jointRef(part->finger, part->joint);
    case Kind::LinkEnd:
        return GraspRef::linkEnd(part->finger, part->joint);
    case Kind::Contact:
        return GraspRef::contactRef(part->finger, part->joint, part->contact);
    }
    return {};
}

std::string refPath(const GraspRef& ref)
{
    using Kind = PartAddress::Kind;
    PartAddress part{.finger = ref.finger, .joint = ref.joint, .contact = ref.contact, .handle = ref.handle};
    switch (ref.kind) {
    case RefKind::None:
        return {};
    case RefKind::Object:
        part.kind = Kind::Object;
        break;
    case RefKind::OutlineHandle:
        part.kind = Kind::OutlineHandle;
        break;
    case RefKind::CentreOfMass:
        part.kind = Kind::CentreOfMass;
        break;
    case RefKind::Finger:
        part.kind = Kind::Finger;
        break;
    case RefKind::Joint:
        part.kind = Kind::Joint;
        break;
    case RefKind::LinkEnd:
        part.kind = Kind::LinkEnd;
        break;
    case RefKind::Contact:
        part.kind = Kind::Contact;
        break;
    }
    return partPath(part);
}

} // namespace prehensile::widgets
