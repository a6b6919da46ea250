// The orbvp program's own small commands (the model on images, the references); run, sweep,
// calibrate and explain are declared in their rooms. Each returns the exit code: 0 done, 2 bad input.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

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
int print_regmap();

}  // namespace orbvp
