#include "LineReader.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace prehensile::cli {

bool LineReader::fill()
{
    if (!error_.empty()) {
        return false;
    }
    for (;;) {
        const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            error_ = std::strerror(errno);
            return false;
        }
        begin_ = 0;
        end_ = static_cast<std::size_t>(n);
        return n > 0;
    }
}

bool LineReader::next(std::string& text, std::size_t& bytes)
{
    text.clear();
    bytes = 0;
    bool any = false;
    for (;;) {
        if (begin_ == end_ && !fill()) {
            return any;
        }
        any = true;
        const char* from = buffer_.data() + begin_;
        const std::size_t available = end_ - begin_;
        const void* newline = std::memchr(from, '\n', available);
        const std::size_t piece =
            newline != nullptr ? static_cast<std::size_t>(static_cast<const char*>(newline) - from) : available;
        if (bytes + piece <= keep_) {
            text.append(from, piece);
        } else if (bytes <= keep_) {
            std::string().swap(text); // too long to hold: the storage goes now, not when the line ends
            // (text = std::string() would keep it: a string moved from a short one keeps its buffer)
        }
        bytes += piece;
        begin_ += piece;
        if (newline != nullptr) {
            ++begin_; // the newline itself
            return true;
        }
    }
}

} // namespace prehensile::cli
