#pragma once
// An enum's names as one table of (value, name) pairs, in place of a switch per enum that spells
// "case X: return name" for each value: nameOf looks a value up, valueOf a name. Lowest layer
// (model), so every folder may use it.

#include <optional>
#include <string_view>

namespace prehensile {

template <class E> struct EnumName {
    E value;
    const char* name;
};

/// The name of `value` in `names` (a C array or std::array of EnumName), or `fallback` when the
/// table has none for it.
template <class Table, class E> constexpr const char* nameOf(const Table& names, E value, const char* fallback)
{
    for (const EnumName<E>& n : names) {
        if (n.value == value) {
            return n.name;
        }
    }
    return fallback;
}

/// The value named `name` in `names`, or nothing.
template <class E, class Table> std::optional<E> valueOf(const Table& names, std::string_view name)
{
    for (const EnumName<E>& n : names) {
        if (name == n.name) {
            return n.value;
        }
    }
    return std::nullopt;
}

} // namespace prehensile
