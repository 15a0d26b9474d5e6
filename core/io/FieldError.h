#pragma once

#include <stdexcept>
#include <string>

namespace prehensile {

/// A problem at one field of a JSON document, thrown while reading a project and turned into a
/// ProjectFileError at the boundary. `path` is the JSON path ("fingers[0].joints[1].q0"), empty
/// for the whole document; message() is the full line, which starts with the path and a colon.
class FieldError : public std::runtime_error {
public:
    FieldError(const std::string& path, const std::string& problem)
        : std::runtime_error(path.empty() ? problem : path + ": " + problem), path_(path),
          message_(path.empty() ? problem : path + ": " + problem)
    {
    }

    const std::string& path() const { return path_; }
    /// The message as a string: what() would end it at an escaped NUL from the file.
    const std::string& message() const { return message_; }

private:
    std::string path_;
    std::string message_;
};

} // namespace prehensile
