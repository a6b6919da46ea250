// Progress of a sweep on stderr: a bar with the ETA when stderr is a terminal, one plain line per
// finished point otherwise (logs, CI, Slurm output files).
#pragma once
#include <mutex>
#include <string>

#include "platform/host/progress_bar.hpp"

namespace orbvp {

class SweepProgress {
public:
    explicit SweepProgress(std::size_t total) : total_(total), bar_(total) {}
    void done(const std::string& what, bool ok, bool reused);  // thread-safe

private:
    std::mutex m_;
    std::size_t total_, finished_ = 0, failed_ = 0, ran_ = 0;
    ProgressBar bar_;
};

}  // namespace orbvp
