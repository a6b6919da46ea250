// `orbvp params` and `orbvp regmap`: the parameter table and the register map as Markdown,
// generated from the declarations themselves; docs/parameters.md and docs/registers.md hold
// their output and tests/cli/test_docs fails when either differs.
#include <cstdio>

#include "modules/control_unit/control_unit.hpp"
#include "platform/cli/commands.hpp"
#include "platform/config/scenario.hpp"
#include "platform/soc/soc_config.hpp"

namespace orbvp {

int print_params() {
    ParamSet p;
    SocConfig::declare(p);
    std::fputs(p.to_markdown().c_str(), stdout);
    return 0;
}

int print_completion(const std::string& shell, const std::vector<CompletionCommand>& commands) {
    ParamSet p;
    SocConfig::declare(p);
    std::vector<std::string> keys;
    for (const auto& s : p.specs()) keys.push_back(s.key);
    keys.insert(keys.end(), scenario_keys().begin(), scenario_keys().end());
    std::fputs(completion_script(shell, commands, keys).c_str(), stdout);
    return 0;
}

void with_register_bank(const std::function<void(const SocConfig&, const RegisterBank&)>& f) {
    ParamSet p;
    SocConfig::declare(p);
    const SocConfig cfg = SocConfig::from(p);
    IrqLine irq;
    ControlUnit cu("control_unit", cfg.accel, irq, cfg.ddr_base, cfg.ddr_bytes());
    f(cfg, cu.bank());
}

int print_regmap() {
    with_register_bank([](const SocConfig&, const RegisterBank& bank) {
        std::printf("| offset | register | access | reset | meaning |\n|---|---|---|---|---|\n");
        for (const Register* r : bank.registers())
            std::printf("| 0x%03X | %s | %s | 0x%X | %s |\n", r->offset(), r->name().c_str(), to_string(r->access()),
                        r->reset_value(), r->description().c_str());
    });
    return 0;
}

}  // namespace orbvp
