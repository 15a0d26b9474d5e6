#include "io/ProjectMigration.h"

#include "io/JsonReader.h"
#include "io/ProjectVocabulary.h"
#include "model/PartPath.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace prehensile {

namespace {

/// A migration lifts a document by one version; `original` is the version the file was written
/// in, which a refusal names (a version 1 file with a version 5 key is not "version 4").
using Migration = Json (*)(Json, int original);

/// "format version 1 has no contact_model (it came with version 5)".
std::string notInVersion(int original, const std::string& what, int since, const char* came = "it came")
{
    return "format version " + std::to_string(original) + " has no " + what + " (" + came + " with version " +
           std::to_string(since) + ")";
}

/// Throws for the first joint of the document that has one of `keys`: a document of version
/// `original` cannot have them, they came with version `since`.
void refuseJointKeys(const Json& document, std::initializer_list<const char*> keys, int original, int since)
{
    const Json* fingers = document.is_object() && document.contains("fingers") ? &document["fingers"] : nullptr;
    if (fingers == nullptr || !fingers->is_array()) {
        return;
    }
    for (std::size_t f = 0; f < fingers->size(); ++f) {
        const Json& finger = (*fingers)[f];
        if (!finger.is_object() || !finger.contains("joints") || !finger["joints"].is_array()) {
            continue;
        }
        for (std::size_t j = 0; j < finger["joints"].size(); ++j) {
            const Json& joint = finger["joints"][j];
            for (const char* key : keys) {
                if (joint.is_object() && joint.contains(key)) {
                    throw FieldError(jointPath(static_cast<int>(f), static_cast<int>(j)) + "." + key,
                                     notInVersion(original, key, since));
                }
            }
        }
    }
}

/// Version 2 adds the optional per-joint key `closing_direction`; a version 1 document has none,
/// so every joint keeps the default closing direction and nothing else changes. A version 1
/// document that has the key was not written by a version 1 writer: it is refused.
Json migrate1To2(Json document, int original)
{
    refuseJointKeys(document, {"closing_direction"}, original, 2);
    return document;
}

/// Calls visit(contact, path) for every contact object (of a base or a link) of the document.
template <class Visit> void forEachContact(const Json& document, const Visit& visit)
{
    const Json* fingers = document.is_object() && document.contains("fingers") ? &document["fingers"] : nullptr;
    if (fingers == nullptr || !fingers->is_array()) {
        return;
    }
    const auto contactsOf = [&](const Json& owner, const std::string& path) {
        if (!owner.is_object() || !owner.contains("contacts") || !owner["contacts"].is_array()) {
            return;
        }
        for (std::size_t k = 0; k < owner["contacts"].size(); ++k) {
            const Json& contact = owner["contacts"][k];
            if (contact.is_object()) {
                visit(contact, path + ".contacts[" + std::to_string(k) + "]");
            }
        }
    };
    for (std::size_t f = 0; f < fingers->size(); ++f) {
        const Json& finger = (*fingers)[f];
        contactsOf(finger, fingerPath(static_cast<int>(f)));
        if (finger.is_object() && finger.contains("joints") && finger["joints"].is_array()) {
            for (std::size_t j = 0; j < finger["joints"].size(); ++j) {
                contactsOf(finger["joints"][j], jointPath(static_cast<int>(f), static_cast<int>(j)));
            }
        }
    }
}

/// Throws for the first contact (of a base or a link) that has one of `keys`: a document of
/// version `original` cannot have them, they came with version `since`.
void refuseContactKeys(const Json& document, std::initializer_list<const char*> keys, int original, int since)
{
    forEachContact(document, [&](const Json& contact, const std::string& path) {
        for (const char* key : keys) {
            if (contact.contains(key)) {
                throw FieldError(path + "." + key, notInVersion(original, key, since));
            }
        }
    });
}

/// Version 3 adds the optional per-contact key `friction`; a version 2 document has none, so every
/// contact is frictionless as before. A version 2 document that has the key is refused.
Json migrate2To3(Json document, int original)
{
    refuseContactKeys(document, {"friction"}, original, 3);
    return document;
}

/// Version 4 adds the loads: the object's optional `mass`, `centre_of_mass` and `external_wrench`
/// and the top-level `gravity`. A version 3 document has none, so it carries no load as before; one
/// that has any of the keys is refused.
Json migrate3To4(Json document, int original)
{
    if (!document.is_object()) {
        return document;
    }
    if (document.contains("gravity")) {
        throw FieldError("gravity", notInVersion(original, "gravity", 4));
    }
    if (document.contains("object") && document["object"].is_object()) {
        static const std::array<std::string, 3> keys{"mass", "centre_of_mass", "external_wrench"};
        for (const std::string& key : keys) {
            if (document["object"].contains(key)) {
                throw FieldError("object." + key, notInVersion(original, key, 4));
            }
        }
    }
    return document;
}

/// Version 5 adds the optional per-contact keys `contact_model` (sliding, the paper's model and the
/// default, rolling or sticking) and `tangential_force`; a version 4 document has neither, so every
/// contact slides as before. One that has either is refused.
Json migrate4To5(Json document, int original)
{
    refuseContactKeys(document, {"contact_model", "tangential_force"}, original, 5);
    return document;
}

/// Version 6 lets an axis of `surface_stiffness` be "rigid"; a version 5 document has numbers
/// only, so it reads as before. One with "rigid" is refused.
Json migrate5To6(Json document, int original)
{
    forEachContact(document, [&](const Json& contact, const std::string& path) {
        if (!contact.contains("surface_stiffness") || !contact["surface_stiffness"].is_object()) {
            return;
        }
        for (const char* axis : {"x", "y", "zeta"}) {
            const Json& s = contact["surface_stiffness"];
            if (s.contains(axis) && s[axis].is_string() && s[axis].get_ref<const std::string&>() == "rigid") {
                throw FieldError(path + ".surface_stiffness." + axis,
                                 notInVersion(original, "rigid surfaces", 6, "they came"));
            }
        }
    });
    return document;
}

/// Version 7 adds link profiles: the optional per-joint keys `profile` and `surface` and the
/// per-contact keys `on`, `segment` and `s` (where a contact lies), and the optional per-joint
/// limits `q_min` and `q_max`, and the optional top-level `palm`. A version 6 document has none:
/// its contacts' pads become profile segments, a step the reader takes on the model
/// (padsToProfile), where that rule lives, and every joint is free as before (its layout is checked
/// with a disc at each finger base). One that has any of the keys is refused.
Json migrate6To7(Json document, int original)
{
    if (document.is_object() && document.contains("palm")) {
        throw FieldError("palm", notInVersion(original, "palm", 7));
    }
    refuseContactKeys(document, {"on", "segment", "s"}, original, 7);
    refuseJointKeys(document, {"profile", "surface", "q_min", "q_max"}, original, 7);
    return document;
}

/// Version 8 adds a finger's optional coupled `joint_stiffness` and `tendons`, a joint's
/// `rest_angle`, and the `path` outline kind (`object.outline.segments`). A version 7 document has
/// none of them and reads exactly as before: the step only stamps the version.
Json migrate7To8(Json document, int /*original*/)
{
    return document;
}

/// Version 9 adds the optional top-level `synergies` (the hand's synergy matrix and stiffnesses). A
/// version 8 document has none and reads exactly as before: the step only stamps the version. A
/// document older than 9 that has the key is refused.
Json migrate8To9(Json document, int original)
{
    if (document.is_object() && document.contains("synergies")) {
        throw FieldError("synergies", notInVersion(original, "synergies", 9, "they came"));
    }
    return document;
}

/// migrations[k] lifts version oldestProjectFormatVersion + k to the next one.
constexpr std::array<Migration, projectFormatVersion - oldestProjectFormatVersion> migrations{
    migrate1To2, migrate2To3, migrate3To4, migrate4To5, migrate5To6, migrate6To7, migrate7To8, migrate8To9};

std::string unsupportedVersion(const std::string& version)
{
    return "unsupported format version " + version + " (this build reads versions " +
           std::to_string(oldestProjectFormatVersion) + " to " + std::to_string(projectFormatVersion) + ")";
}

} // namespace

int projectFormatVersionOf(const Json& document)
{
    const ObjectReader root(document, "");
    const Json& format = root.required("format");
    if (!format.is_string() || format.get_ref<const std::string&>() != projectFormatName) {
        throw FieldError("format", "expected \"" + std::string(projectFormatName) + "\", got " + describeJson(format));
    }
    const Json& version = root.required("version");
    // JSON has one kind of number: 1e0 and 1.0 are the integer 1 as much as 1 is.
    if (version.is_number_float()) {
        const double value = version.get<double>();
        if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e9) {
            const auto number = static_cast<std::int64_t>(value);
            if (number < oldestProjectFormatVersion || number > projectFormatVersion) {
                throw FieldError("version", unsupportedVersion(describeJson(version)));
            }
            return static_cast<int>(number);
        }
    }
    if (!version.is_number_integer()) {
        throw FieldError("version", "expected a whole number, got " + describeJson(version));
    }
    if (version.is_number_unsigned() && version.get<std::uint64_t>() > std::uint64_t{projectFormatVersion}) {
        throw FieldError("version", unsupportedVersion(describeJson(version)));
    }
    const std::int64_t number = version.get<std::int64_t>();
    if (number < oldestProjectFormatVersion || number > projectFormatVersion) {
        throw FieldError("version", unsupportedVersion(describeJson(version)));
    }
    return static_cast<int>(number);
}

Json migrate(Json document, int fromVersion)
{
    if (fromVersion < oldestProjectFormatVersion || fromVersion > projectFormatVersion) {
        throw std::invalid_argument("migrate: no migration from format version " + std::to_string(fromVersion));
    }
    for (int version = fromVersion; version < projectFormatVersion; ++version) {
        document = migrations[static_cast<std::size_t>(version - oldestProjectFormatVersion)](std::move(document),
                                                                                              fromVersion);
    }
    document["version"] = projectFormatVersion;
    return document;
}

} // namespace prehensile
