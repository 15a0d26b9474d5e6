#pragma once

#include <array>
#include <cstddef>
#include <string>

namespace prehensile::cli {

/// Reads the lines of a file descriptor (a file or standard input) one at a time, holding at most
/// a bounded number of bytes of each: a longer line is read to its end but not held, so that a
/// line of gigabytes without a newline costs no memory before it is refused. Every read is
/// checked; a failed one ends the lines and error() says why.
class LineReader {
public:
    /// Reads from fd, which the reader does not own. keep: the most bytes of a line held.
    LineReader(int fd, std::size_t keep) : fd_(fd), keep_(keep) {}

    /// The next line, without its newline, into text; bytes: its whole length. A line longer than
    /// keep leaves text empty (its storage freed). False at the end of the input (or at a failed
    /// read) with nothing read.
    bool next(std::string& text, std::size_t& bytes);

    /// Why a read failed, in words ("Is a directory"); empty at a clean end of the input.
    const std::string& error() const { return error_; }

private:
    /// Refills the buffer; false at the end or on an error.
    bool fill();

    int fd_;
    std::size_t keep_;
    std::array<char, 65536> buffer_{};
    std::size_t begin_ = 0;
    std::size_t end_ = 0;
    std::string error_;
};

} // namespace prehensile::cli
