// How much orbvp says, set once by -q / -v on any command: -q prints errors only (no summary
// line, no SystemC warnings), the default adds orbvp's one-line summary and SystemC's warnings,
// -v also what orbvp checked and SystemC's informational reports, -vv SystemC's debug reports.
// Errors always reach stderr; the data a command prints (params, regmap) is not a message.
#pragma once

namespace orbvp {

class Verbosity {
public:
    // level: -1 quiet, 0 normal, 1.. verbose; sets SystemC's report actions and verbosity too.
    static void set(int level);
    static int level();
    static bool quiet() { return level() < 0; }
    static bool verbose() { return level() > 0; }
    // A printf to stdout shown at `at_least` and above (0: the summary, 1: details).
    static void say(int at_least, const char* format, ...) __attribute__((format(printf, 2, 3)));
};

}  // namespace orbvp
