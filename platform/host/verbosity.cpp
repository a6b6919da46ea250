#include "platform/host/verbosity.hpp"

#include <cstdarg>
#include <cstdio>
#include <systemc>

namespace orbvp {
namespace {
int g_level = 0;
}

void Verbosity::set(int level) {
    using namespace sc_core;
    g_level = level;
    sc_report_handler::set_actions(SC_INFO, level > 0 ? SC_DISPLAY : SC_DO_NOTHING);
    sc_report_handler::set_actions(SC_WARNING, level < 0 ? SC_DO_NOTHING : SC_DISPLAY);
    sc_report_handler::set_verbosity_level(level > 1 ? SC_DEBUG : level > 0 ? SC_HIGH : SC_MEDIUM);
}

int Verbosity::level() { return g_level; }

void Verbosity::say(int at_least, const char* format, ...) {
    if (g_level < at_least) return;
    va_list args;
    va_start(args, format);
    std::vprintf(format, args);
    va_end(args);
}

}  // namespace orbvp
