// The orbvp program's own small commands (the model on images, the references, completion); run, sweep,
// calibrate and explain are declared in their rooms. Each returns the exit code: 0 done, 2 bad input.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "platform/cli/completion.hpp"

namespace orbvp {

struct SocConfig;
class RegisterBank;

struct ExtractOptions {
    std::string image, output;
    std::vector<std::string> sets;
};
int run_extract(const ExtractOptions& o);

struct WordlengthOptions {
    std::vector<std::string> inputs;  // images or folders of images
    std::string outdir;
    std::vector<std::string> sets;
};
int run_wordlength(const WordlengthOptions& o);

int print_params();
// `orbvp completion SHELL`: the script for `commands`, with every parameter and scenario key.
int print_completion(const std::string& shell, const std::vector<CompletionCommand>& commands);
int print_regmap();
int print_c_header();  // orbvp regmap --c-header
// Calls f with the default configuration and the Control Unit's register bank built from it.
void with_register_bank(const std::function<void(const SocConfig&, const RegisterBank&)>& f);

}  // namespace orbvp
