#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace prehensile {

/// Objects keep their keys in file order, so messages and saved files follow the file.
using Json = nlohmann::ordered_json;

/// Deepest nesting a document may have. A version 1 project needs 8 levels; the margin leaves
/// room for later versions while stopping hostile input long before anything recursive does.
inline constexpr std::size_t maxJsonDepth = 64;

/// Where a byte offset falls in a text: 1-based line and column, the column in characters
/// (UTF-8 code points), so it matches what an editor shows.
struct TextPosition {
    std::size_t line = 1;
    std::size_t column = 1;
};
TextPosition textPosition(const std::string& text, std::size_t byteOffset);

/// A string quoted and escaped as JSON for a message, cut short when long.
std::string quoteForMessage(const std::string& text);

/// Paths name values in messages: `fingers[1].joints[0].q0`. A key that is not a plain word
/// (control characters, spaces, dots, brackets, quotes, or very long) is written quoted, as in
/// `object["bad key"]`, so the path stays one readable line.
std::string memberPath(const std::string& objectPath, std::string_view key);
std::string elementPath(const std::string& arrayPath, std::size_t index);

/// Parses strict JSON (no comments, nothing after the value). Beyond what the JSON grammar
/// demands it rejects duplicate keys (JSON leaves their meaning open), numbers that overflow a
/// double and nesting deeper than maxJsonDepth. Throws FieldError: syntax errors name the line
/// and column, the others the path of the field.
Json parseJsonDocument(const std::string& text);

} // namespace prehensile
