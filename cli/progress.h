// Progress on stderr for long work: "ccsmooth: evaluating 1200/4800 faces",
// at most a few times a second, only once the work has run for a moment;
// rewritten in place on a terminal, one line per update otherwise.
#ifndef CCS_CLI_PROGRESS_H
#define CCS_CLI_PROGRESS_H

#include <chrono>
#include <string>

namespace ccs_cli {

class Progress {
public:
    explicit Progress(bool enabled);
    ~Progress();
    void update(const std::string &what, long long done, long long total);
    void finish();  // ends the line on a terminal
    double seconds() const;  // since construction

private:
    using clock = std::chrono::steady_clock;
    bool enabled_, tty_, dirty_ = false;
    clock::time_point start_, last_;
    std::string last_what_;
    long long last_done_ = -1;
};

}  // namespace ccs_cli

#endif
