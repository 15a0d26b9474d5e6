#include "StandardOutput.h"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <unistd.h>

namespace prehensile::cli {

StandardOutput::StandardOutput()
{
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    previous_ = std::cout.rdbuf(this);
}

StandardOutput::~StandardOutput()
{
    flush();
    std::cout.rdbuf(previous_);
}

bool StandardOutput::writeAll(const char* data, std::size_t size)
{
    if (!error_.empty()) {
        return false;
    }
    if (closed_) {
        error_ = "it was closed";
        return false;
    }
    while (size > 0) {
        const ssize_t n = ::write(STDOUT_FILENO, data, size);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            error_ = n < 0 ? std::strerror(errno) : "nothing was written";
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool StandardOutput::flush()
{
    const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return (pending == 0 || writeAll(buffer_.data(), pending)) && error_.empty();
}

bool StandardOutput::close()
{
    const bool flushed = flush();
    if (closed_) {
        return flushed;
    }
    closed_ = true;
    if (::close(STDOUT_FILENO) != 0 && errno != EINTR && error_.empty()) {
        error_ = std::strerror(errno);
    }
    return flushed && error_.empty();
}

StandardOutput::int_type StandardOutput::overflow(int_type c)
{
    if (!flush()) {
        return traits_type::eof();
    }
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
    }
    return traits_type::not_eof(c);
}

std::streamsize StandardOutput::xsputn(const char* s, std::streamsize n)
{
    const auto room = epptr() - pptr();
    if (n <= room) {
        std::memcpy(pptr(), s, static_cast<std::size_t>(n));
        pbump(static_cast<int>(n));
        return n;
    }
    // What is buffered goes first; then a piece that fits is buffered, a larger one written.
    if (!flush()) {
        return 0;
    }
    if (n <= epptr() - pptr()) {
        std::memcpy(pptr(), s, static_cast<std::size_t>(n));
        pbump(static_cast<int>(n));
        return n;
    }
    return writeAll(s, static_cast<std::size_t>(n)) ? n : 0;
}

int StandardOutput::sync()
{
    return flush() ? 0 : -1;
}

} // namespace prehensile::cli
