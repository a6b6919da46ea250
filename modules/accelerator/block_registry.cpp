#include "modules/accelerator/block_registry.hpp"

#include <stdexcept>

namespace orbvp {
namespace {
// A function-local list: registrations run during static initialization, in any order.
std::vector<BlockRegistration>& registry() {
    static std::vector<BlockRegistration> blocks;
    return blocks;
}
}  // namespace

bool register_block(BlockRegistration r) {
    std::vector<BlockRegistration>& blocks = registry();
    if (std::uint32_t(r.opcode) < std::uint32_t(kFirstBlockOpcode) || std::uint32_t(r.opcode) > kLastOpcode)
        throw std::logic_error("block " + r.name + ": opcode " + std::to_string(std::uint32_t(r.opcode)) +
                               " is not a block's (" + std::to_string(std::uint32_t(kFirstBlockOpcode)) + ".." +
                               std::to_string(kLastOpcode) + ")");
    for (const BlockRegistration& b : blocks)
        if (b.name == r.name || b.opcode == r.opcode)
            throw std::logic_error("block " + r.name + ": name or opcode taken by block " + b.name);
    blocks.push_back(std::move(r));
    return true;
}

const std::vector<BlockRegistration>& registered_blocks() { return registry(); }

}  // namespace orbvp
