#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace prehensile {

/// How writeFileSafely treats the file it writes.
struct SafeWriteOptions {
    /// Permission bits of a file that does not exist yet (less the umask); an existing file keeps
    /// its own. 0600 for files that are nobody else's business (recovery files).
    unsigned newFileMode = 0666;
    /// Checks the bytes read back from the temporary file before it replaces the target; a
    /// non-empty return refuses the write with that reason (for projects: that they parse).
    std::function<std::string(std::string_view)> verify;
};

/// Empty when the file was written; otherwise the whole line to show, naming the file and the
/// reason in words ("cannot write /a/b.grasp.json: No space left on device (writing the
/// temporary file /a/.b.grasp.json.tmp-...)").
struct SafeWriteResult {
    std::string error;
    bool ok() const { return error.empty(); }
};

/// The one routine every file the project writes goes through (projects, recovery files,
/// exports, CLI outputs): the bytes go to a temporary file in the target's folder, every write
/// is checked, the file is fsynced and closed (both checked), read back and compared byte for
/// byte (and given to options.verify), then renamed over the target, and the folder is
/// fsynced. On any failure before the rename the temporary file is removed and the target is
/// untouched. A symbolic link is followed: the file it points to is replaced, the link stays.
/// POSIX only (Linux); thread-safe.
SafeWriteResult writeFileSafely(const std::string& path, std::string_view bytes, const SafeWriteOptions& options = {});

} // namespace prehensile
