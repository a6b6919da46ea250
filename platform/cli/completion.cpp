#include "platform/cli/completion.hpp"

#include <functional>
#include <stdexcept>

namespace orbvp {
namespace {

// A word list inside single quotes: our names hold no quote, descriptions may ("the paper's").
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string words(const std::vector<std::string>& w, const std::string& suffix = "") {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : " ") + x + suffix;
    return s;
}

std::string pattern(const std::vector<std::string>& names) {  // a case pattern: -o|--output
    std::string p;
    for (const auto& n : names) p += (p.empty() ? "" : "|") + n;
    return p;
}

std::vector<std::string> option_words(const CompletionCommand& c) {
    std::vector<std::string> w;
    for (const auto& o : c.options) w.insert(w.end(), o.names.begin(), o.names.end());
    w.push_back("--help");
    return w;
}

// A `case` arm per command (both shells' scripts have the same shape): a line per option with a
// fixed set of values, then the assignment of its option words.
std::string command_arms(const std::vector<CompletionCommand>& commands,
                         const std::function<std::string(const CompletionOption&)>& choices,
                         const std::function<std::string(const std::vector<std::string>&)>& options) {
    std::string s;
    for (const auto& c : commands) {
        s += "    " + c.name + ")\n";
        for (const auto& o : c.options)
            if (!o.choices.empty()) s += "        " + choices(o) + "\n";
        s += "        " + options(option_words(c)) + " ;;\n";
    }
    return s;
}

std::vector<std::string> command_names(const std::vector<CompletionCommand>& commands) {
    std::vector<std::string> n;
    for (const auto& c : commands) n.push_back(c.name);
    return n;
}

std::string bash(const std::vector<CompletionCommand>& commands, const std::vector<std::string>& keys) {
    std::string s =
        "# bash completion for orbvp, made by `orbvp completion bash` from its own tables\n"
        "_orbvp() {\n"
        "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} opts=\n"
        "    if [[ $COMP_CWORD -eq 1 ]]; then\n"
        "        COMPREPLY=($(compgen -W " +
        quoted(words(command_names(commands)) + " --help --version") +
        " -- \"$cur\"))\n"
        "        return\n"
        "    fi\n"
        "    if [[ $prev == --set ]]; then\n"
        "        compopt -o nospace 2>/dev/null\n"
        "        COMPREPLY=($(compgen -W " +
        quoted(words(keys, "=")) +
        " -- \"$cur\"))\n"
        "        return\n"
        "    fi\n"
        "    case ${COMP_WORDS[1]} in\n";
    s += command_arms(
        commands,
        [](const CompletionOption& o) {
            return "case $prev in " + pattern(o.names) + ") COMPREPLY=($(compgen -W " + quoted(words(o.choices)) +
                   " -- \"$cur\")); return ;; esac";
        },
        [](const std::vector<std::string>& opts) { return "opts=" + quoted(words(opts)); });
    s += "    esac\n"
         "    if [[ $cur == -* ]]; then\n"
         "        COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "    else\n"
         "        COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "    fi\n"
         "}\n"
         "complete -o filenames -o bashdefault -F _orbvp orbvp\n";
    return s;
}

std::string zsh(const std::vector<CompletionCommand>& commands, const std::vector<std::string>& keys) {
    std::string described;
    for (const auto& c : commands) {
        std::string help;
        for (char ch : c.help) help += ch == ':' ? std::string("\\:") : std::string(1, ch);
        described += "        " + quoted(c.name + ":" + help) + "\n";
    }
    std::string s =
        "#compdef orbvp\n"
        "# zsh completion for orbvp, made by `orbvp completion zsh` from its own tables\n"
        "_orbvp() {\n"
        "    local -a commands keys opts\n"
        "    commands=(\n" +
        described +
        "    )\n"
        "    keys=(" +
        words(keys) +
        ")\n"
        "    if (( CURRENT == 2 )); then\n"
        "        _describe -t commands 'orbvp command' commands\n"
        "        return\n"
        "    fi\n"
        "    if [[ ${words[CURRENT-1]} == --set ]]; then\n"
        "        compadd -S '=' -- $keys\n"
        "        return\n"
        "    fi\n"
        "    case ${words[2]} in\n";
    s += command_arms(
        commands,
        [](const CompletionOption& o) {
            return "case ${words[CURRENT-1]} in " + pattern(o.names) + ") compadd -- " + words(o.choices) +
                   "; return ;; esac";
        },
        [](const std::vector<std::string>& opts) { return "opts=(" + words(opts) + ")"; });
    s += "    esac\n"
         "    if [[ ${words[CURRENT]} == -* ]]; then\n"
         "        compadd -- $opts\n"
         "    else\n"
         "        _files\n"
         "    fi\n"
         "}\n"
         "if [[ ${zsh_eval_context[-1]} == loadautofunc ]]; then\n"
         "    _orbvp \"$@\"\n"
         "else\n"
         "    compdef _orbvp orbvp\n"
         "fi\n";
    return s;
}

}  // namespace

std::string completion_script(const std::string& shell, const std::vector<CompletionCommand>& commands,
                              const std::vector<std::string>& set_keys) {
    if (shell == "bash") return bash(commands, set_keys);
    if (shell == "zsh") return zsh(commands, set_keys);
    throw std::invalid_argument("completion: expected bash or zsh, not '" + shell + "'");
}

}  // namespace orbvp
