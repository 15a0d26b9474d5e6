#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

// Paths name the parts and the values of a grasp as the project file spells them
// (docs/file-format.md): "fingers[1].joints[0].contacts[0].kappa_o". Every message, table, script
// and sweep writes and reads them through this file, so one spelling holds everywhere.

/// "fingers[1]".
std::string fingerPath(int finger);
/// "fingers[1].joints[0]".
std::string jointPath(int finger, int joint);
/// "fingers[1].joints[0].contacts[2]"; joint -1: a palm contact, "fingers[1].contacts[2]".
std::string contactPath(int finger, int joint, int contact);
/// "fingers[1].joint_stiffness[0][2]": an entry of the finger's coupled joint stiffness (version 8).
std::string jointStiffnessPath(int finger, int row, int column);
/// "fingers[1].tendons[0]" (version 8).
std::string tendonPath(int finger, int tendon);
/// "outline.handles[2]": a handle of the object outline on the canvas (not a file field).
std::string outlineHandlePath(int handle);

/// One part of a path: a key with an optional [index].
struct PathPart {
    std::string key;
    std::optional<std::size_t> index;
    std::string text; ///< the part as written, for messages
};

/// Splits "a[1].b.c[2]" into its parts. On a part that does not parse, false, with `error`
/// naming the path up to it and what was expected.
bool splitPath(std::string_view path, std::vector<PathPart>& parts, std::string& error);

/// A part of the grasp (not a value): what a script grabs, selects or snaps.
struct PartAddress {
    enum class Kind { Object, Finger, Joint, LinkEnd, Contact, OutlineHandle, CentreOfMass };
    Kind kind = Kind::Object;
    int finger = -1;
    int joint = -1; ///< -1 for a palm contact
    int contact = -1;
    int handle = -1;

    friend bool operator==(const PartAddress&, const PartAddress&) = default;
};

/// "object", "fingers[1]" (the finger's base), "fingers[1].joints[0]" (the link),
/// "fingers[1].joints[0].end" (the link's end), "fingers[1].joints[0].contacts[0]",
/// "fingers[1].contacts[0]" (a palm contact), "outline.handles[2]" or "object.centre_of_mass";
/// none for any other text.
/// Whether the grasp has that part is the caller's to check.
std::optional<PartAddress> parsePartPath(std::string_view path);
/// The path of a part: the inverse of parsePartPath.
std::string partPath(const PartAddress& part);

} // namespace prehensile
