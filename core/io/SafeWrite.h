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

/// writeFileSafely for a file too large to hold in memory (a batch's results): the bytes are
/// appended piece by piece to the temporary file, and commit() syncs it, reads it back and
/// compares its length and a 64-bit FNV-1a hash of its bytes with those written, then renames it
/// over the target and syncs the folder. Until commit() succeeds the target is untouched; a
/// stream destroyed or abandoned before that removes its temporary file.
class SafeFileStream {
public:
    SafeFileStream() = default;
    ~SafeFileStream();
    SafeFileStream(const SafeFileStream&) = delete;
    SafeFileStream& operator=(const SafeFileStream&) = delete;
    /// Checks the target as writeFileSafely does and creates the temporary file; the error line.
    SafeWriteResult open(const std::string& path, unsigned newFileMode = 0666);
    /// Appends bytes; false (and error() says why) once any write has failed.
    bool write(std::string_view bytes);
    SafeWriteResult commit();
    /// Removes the temporary file; the target stays as it was.
    void abandon();
    const std::string& error() const { return error_; }
    std::size_t size() const { return size_; }

private:
    std::string path_;
    std::string target_;
    std::string folder_;
    std::string temporary_;
    std::string error_;
    int fd_ = -1;
    std::size_t size_ = 0;
    unsigned long long hash_ = 14695981039346656037ULL;
};

} // namespace prehensile
