#include "io/JsonDocument.h"

#include "io/FieldError.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace prehensile {

TextPosition textPosition(const std::string& text, std::size_t byteOffset)
{
    const std::size_t end = std::min(byteOffset, text.size());
    TextPosition position;
    for (std::size_t i = 0; i < end; ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if (byte == '\n') {
            ++position.line;
            position.column = 1;
        } else if ((byte & 0xC0u) != 0x80u) { // UTF-8 continuation bytes do not start a character
            ++position.column;
        }
    }
    return position;
}

namespace {

/// Strings in messages are cut to this many bytes (at a character boundary).
constexpr std::size_t maxQuotedBytes = 40;

bool isPlainKey(std::string_view key)
{
    if (key.empty() || key.size() > maxQuotedBytes) {
        return false;
    }
    return std::all_of(key.begin(), key.end(), [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return byte >= 0x80u || std::isalnum(byte) != 0 || c == '_' || c == '-';
    });
}

} // namespace

std::string quoteForMessage(const std::string& text)
{
    std::string shown = text;
    if (shown.size() > maxQuotedBytes) {
        std::size_t cut = maxQuotedBytes;
        while (cut > 0 && (static_cast<unsigned char>(shown[cut]) & 0xC0u) == 0x80u) {
            --cut;
        }
        shown = shown.substr(0, cut) + "...";
    }
    return Json(shown).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string memberPath(const std::string& objectPath, std::string_view key)
{
    if (!isPlainKey(key)) {
        return objectPath + "[" + quoteForMessage(std::string(key)) + "]";
    }
    return objectPath.empty() ? std::string(key) : objectPath + "." + std::string(key);
}

std::string elementPath(const std::string& arrayPath, std::size_t index)
{
    std::string path = arrayPath;
    path += '[';
    path += std::to_string(index);
    path += ']';
    return path;
}

namespace {

/// How much of nlohmann's "last read" text a syntax error shows.
constexpr std::size_t maxLastReadShown = 24;

/// nlohmann's exception text is "[json.exception.parse_error.101] parse error at line 1,
/// column 9: syntax error while parsing value - <detail>"; keep the detail, we add the position.
std::string syntaxErrorDetail(std::string_view what)
{
    if (const auto at = what.find("parse error"); at != std::string_view::npos) {
        if (const auto colon = what.find(": ", at); colon != std::string_view::npos) {
            what.remove_prefix(colon + 2);
        }
    }
    if (what.starts_with("syntax error while parsing ")) {
        if (const auto dash = what.find(" - "); dash != std::string_view::npos) {
            what.remove_prefix(dash + 3);
        }
    }
    // "; last read: '<token>'" shows the text the parser choked on; past a few characters it
    // is mostly the whitespace since the previous token, and the position says more.
    std::string detail(what);
    const std::string_view marker = "; last read: '";
    if (const auto start = detail.find(marker); start != std::string::npos) {
        const auto expected = detail.find("'; expected ", start + marker.size());
        const auto end = expected != std::string::npos ? expected + 1 : detail.size();
        if (end - start - marker.size() - 1 > maxLastReadShown) {
            detail.erase(start, end - start);
        }
    }
    return detail;
}

/// A literal for a message: a 400-digit number is shown by its start.
std::string shortened(const std::string& literal)
{
    if (literal.size() <= maxQuotedBytes) {
        return literal;
    }
    std::string start = literal.substr(0, maxQuotedBytes);
    start += "...";
    return start;
}

/// nlohmann's out_of_range.406: a number literal that overflows a double.
constexpr int numberOverflowId = 406;

/// Builds the document from SAX events, like nlohmann's own DOM parser, and knows at every
/// event which field it is in, so the checks the grammar does not make can name the field.
class DocumentBuilder final : public nlohmann::json_sax<Json> {
public:
    explicit DocumentBuilder(const std::string& text) : text_(text) {}

    Json takeDocument() { return std::move(root_); }
    const std::optional<FieldError>& error() const { return error_; }

    bool null() override { return add(Json(nullptr)); }
    bool boolean(bool value) override { return add(Json(value)); }
    bool number_integer(number_integer_t value) override { return add(Json(value)); }
    bool number_unsigned(number_unsigned_t value) override { return add(Json(value)); }
    bool number_float(number_float_t value, const string_t&) override { return add(Json(value)); }
    bool string(string_t& value) override { return add(Json(std::move(value))); }
    bool binary(binary_t& value) override { return add(Json(std::move(value))); }

    bool start_object(std::size_t) override { return open(Json::object()); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& key) override
    {
        OpenContainer& top = open_.back();
        top.key = key;
        if (!top.keys.insert(key).second) {
            return fail(FieldError(pendingPath(), "duplicate key"));
        }
        return true;
    }

    bool parse_error(std::size_t bytesRead, const std::string& lastToken, const nlohmann::json::exception& ex) override
    {
        if (ex.id == numberOverflowId) {
            return fail(FieldError(pendingPath(), "expected a finite number, got " + shortened(lastToken) +
                                                      ", which is beyond the range of a double"));
        }
        // bytesRead counts the character the parser stopped at.
        const TextPosition at = textPosition(text_, bytesRead > 0 ? bytesRead - 1 : 0);
        return fail(FieldError("", "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
                                       ": JSON syntax error: " + syntaxErrorDetail(ex.what())));
    }

private:
    struct OpenContainer {
        Json* value = nullptr;
        std::size_t count = 0;                ///< elements added so far (arrays)
        std::string key;                      ///< the member being read (objects)
        std::unordered_set<std::string> keys; ///< keys seen so far (objects)
    };

    /// Appends a value where the parser is; true, so SAX handlers can return it.
    bool add(Json&& value)
    {
        added(std::move(value));
        return true;
    }

    /// Appends a value where the parser is and returns where it now lives.
    Json* added(Json&& value)
    {
        if (open_.empty()) {
            root_ = std::move(value);
            return &root_;
        }
        OpenContainer& top = open_.back();
        if (top.value->is_array()) {
            top.value->push_back(std::move(value));
            ++top.count;
            return &top.value->back();
        }
        // Keys are known to be unique here: append directly instead of ordered_map's linear
        // search for an existing key, which would make a hostile wide object quadratic.
        auto& members = top.value->get_ref<Json::object_t&>();
        members.Container::emplace_back(top.key, std::move(value));
        return &members.back().second;
    }

    bool open(Json&& container)
    {
        if (open_.size() >= maxJsonDepth) {
            // No path: at this depth it would be a line of [0][0][0]... that helps nobody.
            return fail(FieldError("", "JSON nested deeper than " + std::to_string(maxJsonDepth) + " levels"));
        }
        Json* value = added(std::move(container));
        open_.push_back({value, 0, {}, {}});
        return true;
    }

    bool close()
    {
        open_.pop_back();
        return true;
    }

    bool fail(FieldError error)
    {
        error_ = std::move(error);
        return false;
    }

    /// The path of the value the parser is about to read (or has just opened).
    std::string pendingPath() const
    {
        std::string path;
        for (std::size_t i = 0; i < open_.size(); ++i) {
            const OpenContainer& c = open_[i];
            if (c.value->is_array()) {
                // An enclosing array already holds the open element; the innermost one not yet.
                path = elementPath(path, i + 1 < open_.size() ? c.count - 1 : c.count);
            } else {
                path = memberPath(path, c.key);
            }
        }
        return path;
    }

    const std::string& text_;
    Json root_;
    std::vector<OpenContainer> open_;
    std::optional<FieldError> error_;
};

} // namespace

namespace {

/// A text that is not UTF-8 JSON says so in words before the parser sees it: UTF-16 and UTF-32
/// (with or without a byte-order mark) and NUL bytes, which the JSON grammar never allows and
/// which would otherwise end the text early for a C-string reader.
void rejectNonTextBytes(const std::string& text)
{
    auto startsWith = [&](std::string_view prefix) { return std::string_view(text).starts_with(prefix); };
    using namespace std::string_view_literals;
    if (startsWith("\x00\x00\xFE\xFF"sv) || startsWith("\xFF\xFE\x00\x00"sv)) {
        throw FieldError("", "the file is UTF-32 text (it starts with a UTF-32 byte-order mark); save it as UTF-8");
    }
    if (startsWith("\xFE\xFF"sv) || startsWith("\xFF\xFE"sv)) {
        throw FieldError("", "the file is UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8");
    }
    const std::size_t nul = text.find('\0');
    if (nul == std::string::npos) {
        return;
    }
    // ASCII in UTF-16 has every other byte zero: "{\0" or "\0{" at the start.
    if (text.size() >= 2 && (text[0] == '\0') != (text[1] == '\0')) {
        throw FieldError("", "the file looks like UTF-16 text (every other byte is zero); save it as UTF-8");
    }
    const TextPosition at = textPosition(text, nul);
    throw FieldError("", "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
                             ": the file contains a NUL byte (byte " + std::to_string(nul) +
                             "), which a JSON text cannot have: is it a binary or a damaged file?");
}

} // namespace

Json parseJsonDocument(const std::string& text)
{
    rejectNonTextBytes(text);
    DocumentBuilder builder(text);
    const bool ok = Json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, true, false);
    if (builder.error()) {
        throw *builder.error();
    }
    if (!ok) { // every failure goes through parse_error; this is a guard, not a path
        throw FieldError("", "JSON syntax error");
    }
    return builder.takeDocument();
}

} // namespace prehensile
