#include "util/files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace yalta {

namespace {

std::string systemError(const std::string &what, const std::string &path) {
    return "cannot " + what + " '" + path + "': " + std::strerror(errno);
}

class FileDescriptor {
public:
    explicit FileDescriptor(int fd)
        : m_fd(fd) {}
    ~FileDescriptor() {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    FileDescriptor(const FileDescriptor &) = delete;
    FileDescriptor &operator=(const FileDescriptor &) = delete;
    int get() const { return m_fd; }
    int release() {
        int fd = m_fd;
        m_fd = -1;
        return fd;
    }

private:
    int m_fd;
};

bool writeAll(int fd, const std::string &text) {
    std::size_t written = 0;
    while (written < text.size()) {
        ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        written += static_cast<std::size_t>(n);
    }
    return true;
}

} // namespace

Result<std::string> readFile(const std::string &path, std::size_t maxBytes) {
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0)
        return Result<std::string>::failure(systemError("open", path));
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0)
        return Result<std::string>::failure(systemError("read", path));
    if (S_ISDIR(info.st_mode))
        return Result<std::string>::failure("cannot read '" + path + "': it is a folder");
    if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > maxBytes)
        return Result<std::string>::failure("file larger than " + std::to_string(maxBytes >> 20)
                                            + " MiB");
    std::string text;
    if (S_ISREG(info.st_mode))
        text.reserve(static_cast<std::size_t>(info.st_size));
    char buffer[65536];
    for (;;) {
        ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return Result<std::string>::failure(systemError("read", path));
        if (n == 0)
            break;
        // A pipe or a growing file has no size up front: the limit holds while reading too.
        if (text.size() + static_cast<std::size_t>(n) > maxBytes)
            return Result<std::string>::failure("file larger than " + std::to_string(maxBytes >> 20)
                                                + " MiB");
        text.append(buffer, static_cast<std::size_t>(n));
    }
    return Result<std::string>::success(std::move(text));
}

Status writeFileAtomically(const std::string &path, const std::string &text) {
    std::string temporary = path + ".XXXXXX";
    FileDescriptor fd(::mkstemp(temporary.data()));
    if (fd.get() < 0)
        return Status::failure(systemError("create a temporary file beside", path));
    struct stat original {};
    if (::stat(path.c_str(), &original) == 0)
        ::fchmod(fd.get(), original.st_mode & 07777);
    else
        ::fchmod(fd.get(), 0644);
    if (!writeAll(fd.get(), text) || ::fsync(fd.get()) != 0) {
        std::string message = systemError("write", temporary);
        ::unlink(temporary.c_str());
        return Status::failure(message);
    }
    if (::close(fd.release()) != 0 || ::rename(temporary.c_str(), path.c_str()) != 0) {
        std::string message = systemError("replace", path);
        ::unlink(temporary.c_str());
        return Status::failure(message);
    }
    return succeeded();
}

} // namespace yalta
