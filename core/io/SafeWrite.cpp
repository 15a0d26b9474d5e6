// Hand-written on POSIX calls rather than QSaveFile or std::ofstream: the core has no Qt, and
// neither of those fsyncs the file and its folder or reads the bytes back; QSaveFile in Qt 6.4
// also lets a failed flush of a small, still-buffered file pass at commit() (a 0-byte project
// renamed over the original on a full disk).
#include "io/SafeWrite.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace prehensile {

namespace {

std::string reasonOf(int error)
{
    return std::generic_category().message(error);
}

/// The file a write to `path` really replaces: the end of a chain of symbolic links.
std::string resolvedTarget(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path p(path);
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) {
            break;
        }
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    return p.string();
}

std::string folderOf(const std::string& path)
{
    const std::string parent = std::filesystem::path(path).parent_path().string();
    return parent.empty() ? std::string(".") : parent;
}

/// Opens a new temporary file beside `target` (O_EXCL: never an existing one).
int openTemporary(const std::string& target, unsigned mode, std::string& name, int& error)
{
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path t(target);
    const std::string stem = (t.parent_path() / ("." + t.filename().string())).string();
    for (int attempt = 0; attempt < 100; ++attempt) {
        const auto ticks = static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
        name = stem + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)) + "-" +
               std::to_string(ticks % 1000000);
        const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, static_cast<mode_t>(mode));
        if (fd >= 0) {
            return fd;
        }
        if (errno != EEXIST) {
            error = errno;
            return -1;
        }
    }
    error = EEXIST;
    return -1;
}

bool writeAll(int fd, std::string_view bytes, int& error)
{
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left < std::size_t{SSIZE_MAX} ? left : std::size_t{SSIZE_MAX});
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            error = errno;
            return false;
        }
        if (n == 0) {
            error = EIO;
            return false;
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    return true;
}

/// Reads at most limit + 1 bytes of `name`, so that a longer file shows as longer.
bool readBack(const std::string& name, std::size_t limit, std::string& out, int& error)
{
    const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = errno;
        return false;
    }
    out.clear();
    out.reserve(limit + 1);
    char buffer[65536];
    while (out.size() <= limit) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            error = errno;
            ::close(fd);
            return false;
        }
        if (n == 0) {
            break;
        }
        out.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
    return true;
}

/// The checks before any write: the folder exists, the target is a writable regular file or
/// absent. Sets the resolved target, its folder and what is there now.
SafeWriteResult checkTarget(const std::string& path, std::string& target, std::string& folder, struct stat& existing,
                            bool& exists)
{
    if (path.empty()) {
        return {"cannot write: no file name given"};
    }
    target = resolvedTarget(path);
    folder = folderOf(target);
    const std::string head = "cannot write " + path + ": ";

    struct stat folderStat {};
    if (::stat(folder.c_str(), &folderStat) != 0) {
        return {head + "the folder " + folder + " " +
                (errno == ENOENT ? std::string("does not exist") : "cannot be reached: " + reasonOf(errno))};
    }
    if (!S_ISDIR(folderStat.st_mode)) {
        return {head + folder + " is not a folder"};
    }
    exists = ::stat(target.c_str(), &existing) == 0;
    if (exists && S_ISDIR(existing.st_mode)) {
        return {head + "it is a folder"};
    }
    if (exists && !S_ISREG(existing.st_mode)) {
        // A device, a pipe or a socket: a rename would replace it with a plain file.
        return {head + "it is not a regular file (a device, a pipe or a socket); it is left as it is"};
    }
    if (exists && ::access(target.c_str(), W_OK) != 0) {
        return {head + reasonOf(errno) + " (the file is not writable; the existing file is unchanged)"};
    }

    return {};
}

/// 64-bit FNV-1a over bytes, continuing from hash.
unsigned long long fnv1a(unsigned long long hash, std::string_view bytes)
{
    for (const char c : bytes) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    }
    return hash;
}

/// Syncs a folder after a rename into it; empty when done (or the file system cannot).
std::string syncFolder(const std::string& folder)
{
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        const int synced = ::fsync(dir);
        const int error = errno;
        ::close(dir);
        if (synced != 0 && error != EINVAL && error != EROFS) {
            return reasonOf(error);
        }
    }
    return {};
}

} // namespace

SafeWriteResult writeFileSafely(const std::string& path, std::string_view bytes, const SafeWriteOptions& options)
{
    const std::string head = "cannot write " + path + ": ";
    std::string target;
    std::string folder;
    struct stat existing {};
    bool exists = false;
    if (SafeWriteResult refused = checkTarget(path, target, folder, existing, exists); !refused.ok()) {
        return refused;
    }

    std::string temporary;
    int error = 0;
    const int fd = openTemporary(target, options.newFileMode, temporary, error);
    if (fd < 0) {
        return {head + reasonOf(error) + " (creating a temporary file in " + folder + ")"};
    }
    auto failWith = [&](const std::string& reason, const char* stage) {
        ::unlink(temporary.c_str());
        return SafeWriteResult{head + reason + " (" + stage + " the temporary file " + temporary +
                               "; the existing file is unchanged)"};
    };
    if (exists) {
        // Keep the permissions (and, where allowed, the owner) of the file being replaced.
        ::fchmod(fd, existing.st_mode & 07777);
        if (::fchown(fd, existing.st_uid, existing.st_gid) != 0) {
            // Not the owner: the new file is ours, as a save by any editor would leave it.
        }
    }
    if (!writeAll(fd, bytes, error)) {
        ::close(fd);
        return failWith(reasonOf(error), "writing");
    }
    if (::fsync(fd) != 0) {
        error = errno;
        ::close(fd);
        return failWith(reasonOf(error), "syncing");
    }
    if (::close(fd) != 0) {
        return failWith(reasonOf(errno), "closing");
    }
    std::string back;
    if (!readBack(temporary, bytes.size(), back, error)) {
        return failWith(reasonOf(error), "reading back");
    }
    if (back.size() != bytes.size()) {
        return failWith("the disk kept " + std::to_string(back.size()) + " of " + std::to_string(bytes.size()) +
                            " bytes",
                        "checking");
    }
    if (back != bytes) {
        return failWith("the bytes read back differ from the bytes written", "checking");
    }
    if (options.verify) {
        if (const std::string why = options.verify(back); !why.empty()) {
            return failWith(why, "checking");
        }
    }
    if (::rename(temporary.c_str(), target.c_str()) != 0) {
        return failWith(reasonOf(errno), "renaming");
    }
    // The rename is durable only once the folder is: sync it (EINVAL: a file system that cannot).
    if (const std::string why = syncFolder(folder); !why.empty()) {
        return {head + "the file was written, but its folder could not be synced to disk: " + why};
    }
    return {};
}

SafeFileStream::~SafeFileStream()
{
    abandon();
}

SafeWriteResult SafeFileStream::open(const std::string& path, unsigned newFileMode)
{
    abandon();
    path_ = path;
    size_ = 0;
    hash_ = 14695981039346656037ULL;
    error_.clear();
    struct stat existing {};
    bool exists = false;
    if (SafeWriteResult refused = checkTarget(path, target_, folder_, existing, exists); !refused.ok()) {
        error_ = refused.error;
        return refused;
    }
    int error = 0;
    fd_ = openTemporary(target_, newFileMode, temporary_, error);
    if (fd_ < 0) {
        error_ = "cannot write " + path + ": " + reasonOf(error) + " (creating a temporary file in " + folder_ + ")";
        return {error_};
    }
    if (exists) {
        ::fchmod(fd_, existing.st_mode & 07777);
        if (::fchown(fd_, existing.st_uid, existing.st_gid) != 0) {
            // Not the owner: the new file is ours.
        }
    }
    return {};
}

bool SafeFileStream::write(std::string_view bytes)
{
    if (fd_ < 0 || !error_.empty()) {
        if (error_.empty()) {
            error_ = "cannot write " + path_ + ": the file is not open";
        }
        return false;
    }
    int error = 0;
    if (!writeAll(fd_, bytes, error)) {
        error_ = "cannot write " + path_ + ": " + reasonOf(error) + " (writing the temporary file " + temporary_ +
                 "; the existing file is unchanged)";
        abandon();
        return false;
    }
    size_ += bytes.size();
    hash_ = fnv1a(hash_, bytes);
    return true;
}

SafeWriteResult SafeFileStream::commit()
{
    if (fd_ < 0 || !error_.empty()) {
        return {error_.empty() ? "cannot write " + path_ + ": the file is not open" : error_};
    }
    const std::string head = "cannot write " + path_ + ": ";
    const auto failWith = [&](const std::string& reason, const char* stage) {
        error_ =
            head + reason + " (" + stage + " the temporary file " + temporary_ + "; the existing file is unchanged)";
        abandon();
        return SafeWriteResult{error_};
    };
    if (::fsync(fd_) != 0) {
        return failWith(reasonOf(errno), "syncing");
    }
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) {
        return failWith(reasonOf(errno), "closing");
    }
    const int in = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) {
        return failWith(reasonOf(errno), "reading back");
    }
    std::size_t back = 0;
    unsigned long long hash = 14695981039346656037ULL;
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(in, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int error = errno;
            ::close(in);
            return failWith(reasonOf(error), "reading back");
        }
        if (n == 0) {
            break;
        }
        back += static_cast<std::size_t>(n);
        hash = fnv1a(hash, std::string_view(buffer, static_cast<std::size_t>(n)));
    }
    ::close(in);
    if (back != size_) {
        return failWith("the disk kept " + std::to_string(back) + " of " + std::to_string(size_) + " bytes",
                        "checking");
    }
    if (hash != hash_) {
        return failWith("the bytes read back differ from the bytes written", "checking");
    }
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
        return failWith(reasonOf(errno), "renaming");
    }
    temporary_.clear();
    if (const std::string why = syncFolder(folder_); !why.empty()) {
        error_ = head + "the file was written, but its folder could not be synced to disk: " + why;
        return {error_};
    }
    return {};
}

void SafeFileStream::abandon()
{
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!temporary_.empty()) {
        ::unlink(temporary_.c_str());
        temporary_.clear();
    }
}

} // namespace prehensile
