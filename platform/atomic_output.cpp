#include "platform/atomic_output.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace orbvp {
namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
    const fs::path t(target_);
    staging_ = (t.parent_path() / ("." + t.filename().string() + ".partial." + std::to_string(::getpid()))).string();
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
    }
}

void AtomicOutput::commit() {
    std::error_code ec;
    if (fs::is_directory(target_, ec)) fs::remove_all(target_, ec);  // a run replaces its OUTDIR whole
    fs::rename(staging_, target_, ec);
    if (ec) throw std::runtime_error(target_ + ": cannot write output (" + ec.message() + ")");
    committed_ = true;
}

void write_text_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace orbvp
