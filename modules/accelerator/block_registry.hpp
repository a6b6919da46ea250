// Blocks added to the accelerator without editing it (docs/adding-a-block.md). A block
// registers itself from its own source file, at static initialization: its name, the command
// the Control Unit dispatches to it and how to build and wire it. Every OrbAccelerator built
// afterwards holds it; blocks(), costs(), the report, the energy model and the traces see it
// like the paper's blocks, and the Control Unit sends it a BlockOp::Run for each command word
// with its opcode.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "modules/common/accelerator_block.hpp"
#include "modules/control_unit/command_list.hpp"

namespace orbvp {

class OrbAccelerator;

struct BlockRegistration {
    std::string name;     // its SystemC name: report key, trace track, Control Unit socket
    std::string command;  // the command's name in the report's frames[].commands
    Opcode opcode;        // kFirstBlockOpcode or above
    // Constructs the block inside the accelerator and binds its memory sockets (its cmd
    // socket the accelerator binds).
    std::function<std::unique_ptr<AcceleratorBlock>(OrbAccelerator&, const AccelConfig&)> make;
};

// Adds a registration; throws std::logic_error when its name or opcode is taken or its opcode
// is a built-in one. Returns true, for a namespace-scope `const bool registered = ...`.
bool register_block(BlockRegistration r);
const std::vector<BlockRegistration>& registered_blocks();

}  // namespace orbvp
