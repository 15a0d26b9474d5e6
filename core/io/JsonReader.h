#pragma once

#include "io/FieldError.h"
#include "io/JsonDocument.h"

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

/// Typed reading of a parsed JSON document with the path of every value at hand, so each
/// problem is reported at its field. Every function throws FieldError.

/// A short description of a value for messages: `string "abc"`, `-3`, `true`, `null`,
/// `an array`, `an object`.
std::string describeJson(const Json& value);

/// A finite number; JSON integers are accepted.
double readNumber(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
bool readBoolean(const Json& value, const std::string& path);
/// An array of at most maxCount elements; tooMany names what is counted ("fingers",
/// "joints per finger"), as in "at most 16 fingers, got 17".
const Json& readArray(const Json& value, const std::string& path, std::size_t maxCount, std::string_view tooMany);

/// The word of a file for an enum value.
template <typename Enum> struct EnumName {
    Enum value;
    std::string_view name;
};

/// `"left" or "right"`, `"a", "b" or "c"`.
std::string quotedAlternatives(const std::vector<std::string_view>& names);

/// One of the given words, as its enum value.
template <typename Enum, std::size_t N>
Enum readChoice(const Json& value, const std::string& path, const std::array<EnumName<Enum>, N>& names)
{
    if (value.is_string()) {
        for (const EnumName<Enum>& n : names) {
            if (value.get_ref<const std::string&>() == n.name) {
                return n.value;
            }
        }
    }
    std::vector<std::string_view> words;
    words.reserve(N);
    for (const EnumName<Enum>& n : names) {
        words.push_back(n.name);
    }
    // A wrong word is shown as the word alone: `expected "left" or "right", got "up"`.
    const std::string got =
        value.is_string() ? quoteForMessage(value.get_ref<const std::string&>()) : describeJson(value);
    throw FieldError(path, "expected " + quotedAlternatives(words) + ", got " + got);
}

template <typename Enum, std::size_t N> std::string_view nameOf(const std::array<EnumName<Enum>, N>& names, Enum value)
{
    for (const EnumName<Enum>& n : names) {
        if (n.value == value) {
            return n.name;
        }
    }
    return names.front().name;
}

/// The allowed key closest to an unknown one when it is close enough to be a typo, else empty.
std::string_view closestKey(std::string_view unknown, std::initializer_list<std::string_view> allowed);

/// A JSON object at a path, read member by member.
class ObjectReader {
public:
    /// Throws unless `value` is an object.
    ObjectReader(const Json& value, std::string path);
    /// Also rejects any key outside `allowedKeys`.
    ObjectReader(const Json& value, std::string path, std::initializer_list<std::string_view> allowedKeys);

    /// Rejects the first key (in file order) outside `allowedKeys`, suggesting the closest one
    /// or listing them. `context` is added to the list, e.g. `for kind "circle"`.
    void allowOnly(std::initializer_list<std::string_view> allowedKeys, std::string_view context = {}) const;

    const Json& required(std::string_view key) const;
    /// nullptr when the key is absent.
    const Json* optional(std::string_view key) const;

    double number(std::string_view key) const;
    double number(std::string_view key, double fallback) const;
    std::string string(std::string_view key, const std::string& fallback) const;
    bool boolean(std::string_view key, bool fallback) const;

    std::string pathOf(std::string_view key) const { return memberPath(path_, key); }
    const std::string& path() const { return path_; }

private:
    const Json& object_;
    std::string path_;
};

} // namespace prehensile
