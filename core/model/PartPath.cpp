#include "model/PartPath.h"

#include <charconv>
#include <limits>

namespace prehensile {

std::string fingerPath(int finger)
{
    return "fingers[" + std::to_string(finger) + "]";
}

std::string jointPath(int finger, int joint)
{
    return fingerPath(finger) + ".joints[" + std::to_string(joint) + "]";
}

std::string contactPath(int finger, int joint, int contact)
{
    return (joint < 0 ? fingerPath(finger) : jointPath(finger, joint)) + ".contacts[" + std::to_string(contact) + "]";
}

std::string jointStiffnessPath(int finger, int row, int column)
{
    return fingerPath(finger) + ".joint_stiffness[" + std::to_string(row) + "][" + std::to_string(column) + "]";
}

std::string tendonPath(int finger, int tendon)
{
    return fingerPath(finger) + ".tendons[" + std::to_string(tendon) + "]";
}

std::string outlineHandlePath(int handle)
{
    return "outline.handles[" + std::to_string(handle) + "]";
}

bool splitPath(std::string_view path, std::vector<PathPart>& parts, std::string& error)
{
    std::string prefix;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = path.find('.', start);
        const std::string_view text =
            path.substr(start, dot == std::string_view::npos ? path.size() - start : dot - start);
        const std::string where = prefix + std::string(text);
        PathPart part;
        part.text = std::string(text);
        const std::size_t open = text.find('[');
        part.key = std::string(text.substr(0, open));
        if (part.key.empty()) {
            error = path.empty() ? std::string("parameter path: the path is empty") : where + ": expected a key";
            return false;
        }
        if (open != std::string_view::npos) {
            const std::string_view inside = text.substr(open + 1);
            std::size_t value = 0;
            const auto [end, ec] = std::from_chars(inside.data(), inside.data() + inside.size(), value);
            if (ec != std::errc() || end == inside.data() || end != inside.data() + inside.size() - 1 ||
                inside.back() != ']') {
                error = where + ": expected a non-negative index in brackets, as in " + part.key + "[0]";
                return false;
            }
            part.index = value;
        }
        parts.push_back(part);
        if (dot == std::string_view::npos) {
            return true;
        }
        prefix = where + ".";
        start = dot + 1;
    }
}

namespace {

/// The index of `part` if its key is `key` and it has one that fits an int.
std::optional<int> indexOf(const PathPart& part, const char* key)
{
    if (part.key != key || !part.index || *part.index > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return std::nullopt;
    }
    return static_cast<int>(*part.index);
}

} // namespace

std::optional<PartAddress> parsePartPath(std::string_view path)
{
    std::vector<PathPart> parts;
    std::string error;
    if (!splitPath(path, parts, error)) {
        return std::nullopt;
    }
    using Kind = PartAddress::Kind;
    PartAddress a;
    if (parts.size() == 1 && parts[0].key == "object" && !parts[0].index) {
        return a;
    }
    if (parts.size() == 2 && parts[0].key == "object" && !parts[0].index && parts[1].key == "centre_of_mass" &&
        !parts[1].index) {
        a.kind = Kind::CentreOfMass;
        return a;
    }
    if (parts.size() == 2 && parts[0].key == "outline" && !parts[0].index) {
        if (const auto h = indexOf(parts[1], "handles")) {
            a.kind = Kind::OutlineHandle;
            a.handle = *h;
            return a;
        }
        return std::nullopt;
    }
    const auto finger = parts.empty() ? std::nullopt : indexOf(parts[0], "fingers");
    if (!finger) {
        return std::nullopt;
    }
    a.finger = *finger;
    a.kind = Kind::Finger;
    std::size_t at = 1;
    if (at < parts.size() && parts[at].key == "joints") {
        const auto joint = indexOf(parts[at], "joints");
        if (!joint) {
            return std::nullopt;
        }
        a.joint = *joint;
        a.kind = Kind::Joint;
        ++at;
        if (at < parts.size() && parts[at].key == "end" && !parts[at].index) {
            a.kind = Kind::LinkEnd;
            ++at;
            return at == parts.size() ? std::optional(a) : std::nullopt;
        }
    }
    if (at < parts.size()) {
        const auto contact = indexOf(parts[at], "contacts");
        if (!contact) {
            return std::nullopt;
        }
        a.contact = *contact;
        a.kind = Kind::Contact;
        ++at;
    }
    return at == parts.size() ? std::optional(a) : std::nullopt;
}

std::string partPath(const PartAddress& part)
{
    using Kind = PartAddress::Kind;
    switch (part.kind) {
    case Kind::Object:
        return "object";
    case Kind::Finger:
        return fingerPath(part.finger);
    case Kind::Joint:
        return jointPath(part.finger, part.joint);
    case Kind::LinkEnd:
        return jointPath(part.finger, part.joint) + ".end";
    case Kind::Contact:
        return contactPath(part.finger, part.joint, part.contact);
    case Kind::OutlineHandle:
        return outlineHandlePath(part.handle);
    case Kind::CentreOfMass:
        return "object.centre_of_mass";
    }
    return {};
}

} // namespace prehensile
