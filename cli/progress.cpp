#include "progress.h"

#include <cstdio>

#include <unistd.h>

namespace ccs_cli {

Progress::Progress(bool enabled)
    : enabled_(enabled), tty_(isatty(2) != 0), start_(clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

double Progress::seconds() const
{
    return std::chrono::duration<double>(clock::now() - start_).count();
}

void Progress::update(const std::string &what, long long done, long long total)
{
    if (!enabled_) return;
    auto now = clock::now();
    double since_start = std::chrono::duration<double>(now - start_).count();
    double since_last = std::chrono::duration<double>(now - last_).count();
    double interval = tty_ ? 0.25 : 2.0;
    if (since_start < 1.0 || (since_last < interval && done != total)) return;
    if (what == last_what_ && done == last_done_) return;
    last_what_ = what;
    last_done_ = done;
    last_ = now;
    std::fprintf(stderr, "%sccsmooth: %s %lld/%lld faces%s", tty_ ? "\r" : "", what.c_str(), done,
                 total, tty_ ? "\033[K" : "\n");
    dirty_ = tty_;
}

void Progress::finish()
{
    if (dirty_) std::fputc('\n', stderr);
    dirty_ = false;
}

}  // namespace ccs_cli
