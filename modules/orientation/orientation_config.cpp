// OrientationConfig's parameter lines, apart from the kernel so that the kernel compiles
// without the parameter code (the ARM firmware of extractor.engine=arm builds it).
#include "modules/orientation/orientation_kernel.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

const ParamTable<OrientationConfig>& OrientationConfig::params() {
    static const auto table =
        ParamTable<OrientationConfig>()
            .integer("orientation.word_length", &OrientationConfig::word_length, 8, 4, 21, "bits",
                     "N, bits kept of the moments after dropping common leading zeros (paper: 8)")
            .integer("orientation.frac_bits", &OrientationConfig::frac_bits, 14, 6, 20, "bits",
                     "fraction bits of sin/cos in RAM2: Q1.14 fits a 16-bit word (paper silent)")
            .range(12, 15, "assumption: Q1.12 to Q1.15, the fractions a 16-bit word holds with the sign");
    return table;
}

OrientationConfig::OrientationConfig() { params().set_defaults(*this); }

}  // namespace orbvp
