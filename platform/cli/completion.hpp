// `orbvp completion bash|zsh`: a completion script made from the program's own tables (its
// commands and options as the command line declares them, every parameter key and scenario key
// for --set), so it never falls behind them. Installed as
// share/bash-completion/completions/orbvp and share/zsh/site-functions/_orbvp.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

struct CompletionOption {
    std::vector<std::string> names;    // "-o", "--output"
    bool takes_value = false;          // else a flag
    std::vector<std::string> choices;  // the values it accepts, when they are a fixed set
};

struct CompletionCommand {
    std::string name, help;
    std::vector<CompletionOption> options;
};

// The script for `shell` ("bash" or "zsh"); `set_keys` are what --set accepts before its '='.
std::string completion_script(const std::string& shell, const std::vector<CompletionCommand>& commands,
                              const std::vector<std::string>& set_keys);

}  // namespace orbvp
