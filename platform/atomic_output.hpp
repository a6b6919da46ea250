// Outputs appear whole or not at all: everything is written under a temporary name beside the
// target and renamed into place on commit(); an object destroyed uncommitted removes its files.
#pragma once
#include <string>

namespace orbvp {

class AtomicOutput {
public:
    explicit AtomicOutput(std::string target);  // a file or a folder path
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::string& staging() const { return staging_; }  // write here
    void commit();                                           // rename staging -> target

private:
    std::string target_, staging_;
    bool committed_ = false;
};

// Writes text to a file or throws std::runtime_error naming it.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace orbvp
