#pragma once

#include <array>
#include <cstddef>
#include <streambuf>
#include <string>

namespace prehensile::cli {

/// Standard output with every write checked. main() installs one as std::cout's buffer, so
/// whatever a command prints goes through it: bytes are buffered and written to file descriptor 1
/// with each write checked (a short write continued, an interrupted one retried), and the first
/// failure is kept with its reason. After a failure the rest is dropped: a full disk is not
/// written to again and again.
class StandardOutput : public std::streambuf {
public:
    StandardOutput();
    ~StandardOutput() override;
    StandardOutput(const StandardOutput&) = delete;
    StandardOutput& operator=(const StandardOutput&) = delete;

    /// Writes what is buffered; false when that or any earlier write failed.
    bool flush();
    /// Flushes, then closes file descriptor 1, the close checked too (a file system may report a
    /// failed write only there). False when anything failed.
    bool close();
    /// Why a write failed, in words ("No space left on device"); empty while none has.
    const std::string& error() const { return error_; }

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

private:
    bool writeAll(const char* data, std::size_t size);

    std::array<char, 65536> buffer_{};
    std::streambuf* previous_ = nullptr;
    std::string error_;
    bool closed_ = false;
};

} // namespace prehensile::cli
