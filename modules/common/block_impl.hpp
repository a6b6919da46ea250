// What computes a block's results: its C++ kernel, or its Verilog Verilated and clocked cycle by
// cycle (bit-identical, slower). The `*.impl` parameters choose it.
#pragma once

namespace orbvp {

enum class BlockImpl { Model, Rtl };

}  // namespace orbvp
