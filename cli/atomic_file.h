// A file written under a temporary name in its target folder and renamed
// into place only when complete, so an error never leaves a half-written
// file behind.
#ifndef CCS_CLI_ATOMIC_FILE_H
#define CCS_CLI_ATOMIC_FILE_H

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace ccs_cli {

class AtomicFile {
public:
    AtomicFile() = default;
    ~AtomicFile();  // discards the temporary file unless committed
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    // Creates the temporary file beside `target`. err: "target: reason".
    bool open(const std::string &target, std::string &err);
    bool write(const void *data, size_t bytes);  // false once any write failed
    bool write(const std::string &s) { return write(s.data(), s.size()); }
    // Writes at a byte offset (pwrite), not through the stream: safe from
    // several threads at once; do not mix with write() on one file.
    bool write_at(const void *data, size_t bytes, uint64_t offset);
    // Reserves the file's final size on disk up front where the file system
    // can (Linux fallocate): the kernel's writes then skip delayed block
    // allocation, and a full disk fails here, before the work. Unsupported
    // file systems are not an error; a full disk fails the file.
    bool preallocate(uint64_t bytes);
    // Flushes, closes and renames onto the target.
    bool commit(std::string &err);
    void discard();

    const std::string &target() const { return target_; }
    // "target: write failed: reason" once a write failed, else empty.
    std::string error() const;

private:
    std::FILE *file_ = nullptr;
    std::string target_, temp_;
    std::atomic<bool> failed_{false};
    std::atomic<int> errno_{0};
};

}  // namespace ccs_cli

#endif
