#include "io/JsonReader.h"

#include "model/Validation.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace prehensile {

namespace {

std::string quotedList(std::initializer_list<std::string_view> names)
{
    std::string list;
    for (std::string_view name : names) {
        if (!list.empty()) {
            list += ", ";
        }
        list += '"';
        list += name;
        list += '"';
    }
    return list;
}

/// Levenshtein distance, ignoring case: "Stiffness" is a typo of "stiffness" too.
std::size_t editDistance(std::string_view a, std::string_view b)
{
    std::vector<std::size_t> previous(b.size() + 1);
    std::vector<std::size_t> current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (same ? 0 : 1)});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

} // namespace

std::string describeJson(const Json& value)
{
    switch (value.type()) {
    case Json::value_t::string:
        return "string " + quoteForMessage(value.get_ref<const std::string&>());
    case Json::value_t::number_integer:
        return std::to_string(value.get<std::int64_t>());
    case Json::value_t::number_unsigned:
        return std::to_string(value.get<std::uint64_t>());
    case Json::value_t::number_float:
        return formatNumber(value.get<double>());
    case Json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
    case Json::value_t::null:
        return "null";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    default:
        return "a value of type " + std::string(value.type_name());
    }
}

double readNumber(const Json& value, const std::string& path)
{
    if (!value.is_number()) {
        throw FieldError(path, "expected a number, got " + describeJson(value));
    }
    const double number = value.get<double>();
    if (!std::isfinite(number)) {
        throw FieldError(path, "expected a finite number, got " + formatNumber(number));
    }
    return number;
}

std::string readString(const Json& value, const std::string& path)
{
    if (!value.is_string()) {
        throw FieldError(path, "expected a string, got " + describeJson(value));
    }
    return value.get<std::string>();
}

bool readBoolean(const Json& value, const std::string& path)
{
    if (!value.is_boolean()) {
        throw FieldError(path, "expected true or false, got " + describeJson(value));
    }
    return value.get<bool>();
}

const Json& readArray(const Json& value, const std::string& path, std::size_t maxCount, std::string_view tooMany)
{
    if (!value.is_array()) {
        throw FieldError(path, "expected an array, got " + describeJson(value));
    }
    if (value.size() > maxCount) {
        throw FieldError(path, "at most " + std::to_string(maxCount) + " " + std::string(tooMany) + ", got " +
                                   std::to_string(value.size()));
    }
    return value;
}

std::string quotedAlternatives(const std::vector<std::string_view>& names)
{
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) {
            text += i + 1 == names.size() ? " or " : ", ";
        }
        text += '"';
        text += names[i];
        text += '"';
    }
    return text;
}

std::string_view closestKey(std::string_view unknown, std::initializer_list<std::string_view> allowed)
{
    std::string_view best;
    std::size_t bestDistance = 0;
    for (std::string_view key : allowed) {
        const std::size_t d = editDistance(unknown, key);
        if (best.empty() || d < bestDistance) {
            best = key;
            bestDistance = d;
        }
    }
    // A typo changes at most a third of the letters; past that a guess misleads more than it helps.
    const std::size_t longer = std::max(unknown.size(), best.size());
    return 3 * bestDistance <= longer ? best : std::string_view{};
}

ObjectReader::ObjectReader(const Json& value, std::string path) : object_(value), path_(std::move(path))
{
    if (!object_.is_object()) {
        throw FieldError(path_, "expected an object, got " + describeJson(object_));
    }
}

ObjectReader::ObjectReader(const Json& value, std::string path, std::initializer_list<std::string_view> allowedKeys)
    : ObjectReader(value, std::move(path))
{
    allowOnly(allowedKeys);
}

void ObjectReader::allowOnly(std::initializer_list<std::string_view> allowedKeys, std::string_view context) const
{
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        const std::string& key = it.key();
        if (std::find(allowedKeys.begin(), allowedKeys.end(), key) != allowedKeys.end()) {
            continue;
        }
        const std::string_view suggestion = closestKey(key, allowedKeys);
        if (!suggestion.empty()) {
            throw FieldError(pathOf(key), "unknown key (did you mean \"" + std::string(suggestion) + "\"?)");
        }
        const std::string where = context.empty() ? std::string() : " " + std::string(context);
        throw FieldError(pathOf(key), "unknown key (allowed keys" + where + ": " + quotedList(allowedKeys) + ")");
    }
}

const Json& ObjectReader::required(std::string_view key) const
{
    if (const Json* value = optional(key)) {
        return *value;
    }
    throw FieldError(path_, "missing required key \"" + std::string(key) + "\"");
}

const Json* ObjectReader::optional(std::string_view key) const
{
    const auto it = object_.find(std::string(key));
    return it == object_.end() ? nullptr : &*it;
}

double ObjectReader::number(std::string_view key) const
{
    return readNumber(required(key), pathOf(key));
}

double ObjectReader::number(std::string_view key, double fallback) const
{
    const Json* value = optional(key);
    return value ? readNumber(*value, pathOf(key)) : fallback;
}

std::string ObjectReader::string(std::string_view key, const std::string& fallback) const
{
    const Json* value = optional(key);
    return value ? readString(*value, pathOf(key)) : fallback;
}

bool ObjectReader::boolean(std::string_view key, bool fallback) const
{
    const Json* value = optional(key);
    return value ? readBoolean(*value, pathOf(key)) : fallback;
}

} // namespace prehensile
