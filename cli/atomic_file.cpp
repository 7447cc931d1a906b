#include "atomic_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ccs_cli {

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::open(const std::string &target, std::string &err)
{
    discard();
    target_ = target;
    std::string dir, base;
    size_t slash = target.find_last_of('/');
    if (slash == std::string::npos) {
        dir = ".";
        base = target;
    } else {
        dir = slash == 0 ? "/" : target.substr(0, slash);
        base = target.substr(slash + 1);
    }
    if (base.empty()) {
        err = target + ": not a file name";
        return false;
    }
    std::string tmpl = (dir == "/" ? std::string("/") : dir + "/") + "." + base + ".tmp-XXXXXX";
    std::string buf = tmpl;
    int fd = mkstemp(&buf[0]);
    if (fd < 0) {
        err = target + ": " + std::strerror(errno);
        return false;
    }
    // mkstemp creates 0600; give the file the usual umask-based mode.
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    file_ = fdopen(fd, "wb");
    if (!file_) {
        err = target + ": " + std::strerror(errno);
        close(fd);
        unlink(buf.c_str());
        return false;
    }
    temp_ = buf;
    failed_ = false;
    return true;
}

bool AtomicFile::write(const void *data, size_t bytes)
{
    if (!file_ || failed_) return false;
    if (bytes && std::fwrite(data, 1, bytes, file_) != bytes) {
        failed_ = true;
        errno_ = errno;
    }
    return !failed_;
}

bool AtomicFile::write_at(const void *data, size_t bytes, uint64_t offset)
{
    if (!file_ || failed_) return false;
    const int fd = fileno(file_);
    const char *p = static_cast<const char *>(data);
    while (bytes > 0) {
        ssize_t n = pwrite(fd, p, bytes, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            errno_ = n < 0 ? errno : EIO;
            failed_ = true;
            return false;
        }
        p += n;
        bytes -= static_cast<size_t>(n);
        offset += static_cast<uint64_t>(n);
    }
    return true;
}

bool AtomicFile::preallocate(uint64_t bytes)
{
    if (!file_ || failed_) return false;
#if defined(__linux__)
    if (bytes > 0 && fallocate(fileno(file_), 0, 0, static_cast<off_t>(bytes)) != 0 &&
        (errno == ENOSPC || errno == EFBIG || errno == EDQUOT)) {
        errno_ = errno;
        failed_ = true;
        return false;
    }
#else
    (void)bytes;
#endif
    return true;
}

std::string AtomicFile::error() const
{
    if (!failed_) return "";
    return target_ + ": write failed: " + (errno_ ? std::strerror(errno_.load()) : "I/O error");
}

bool AtomicFile::commit(std::string &err)
{
    if (!file_) {
        err = target_ + ": not open";
        return false;
    }
    if (!failed_ && std::fflush(file_) != 0) {
        failed_ = true;
        errno_ = errno;
    }
    if (!failed_ && std::ferror(file_)) failed_ = true;
    int rc = std::fclose(file_);
    file_ = nullptr;
    if (!failed_ && rc != 0) {
        failed_ = true;
        errno_ = errno;
    }
    if (failed_) {
        err = target_ + ": write failed: " + (errno_ ? std::strerror(errno_.load()) : "I/O error");
        unlink(temp_.c_str());
        temp_.clear();
        return false;
    }
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        err = target_ + ": " + std::strerror(errno);
        unlink(temp_.c_str());
        temp_.clear();
        return false;
    }
    temp_.clear();
    return true;
}

void AtomicFile::discard()
{
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
    }
    if (!temp_.empty()) {
        unlink(temp_.c_str());
        temp_.clear();
    }
}

}  // namespace ccs_cli
