// A file written under a temporary name in its target folder and renamed
// into place only when complete, so an error never leaves a half-written
// file behind.
#ifndef CCS_CLI_ATOMIC_FILE_H
#define CCS_CLI_ATOMIC_FILE_H

#include <cstddef>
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
    // Flushes, closes and renames onto the target.
    bool commit(std::string &err);
    void discard();

    const std::string &target() const { return target_; }

private:
    std::FILE *file_ = nullptr;
    std::string target_, temp_;
    bool failed_ = false;
    int errno_ = 0;
};

}  // namespace ccs_cli

#endif
