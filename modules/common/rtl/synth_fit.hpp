// A block's resources as a least-squares fit (Eigen) over the rows of its committed Yosys table
// (synth_result.hpp), in relative residuals: each resource is a linear combination of basis
// terms of the parameter point, which the block chooses from its RTL's structure (say, stages
// x widths for a pipeline).
// Between and beyond the synthesized points the model follows the fitted form; at them it is
// within the residual the fit reports.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "modules/common/rtl/synth_result.hpp"

namespace orbvp {

class SynthFit {
public:
    using Basis = std::function<std::vector<double>(const std::array<int, 3>& parameters)>;
    SynthFit(const std::vector<SynthResult>& rows, Basis basis);

    // The fitted aluts, registers, dsps, memory_bits at a parameter point (rounded to whole cells).
    SynthResult at(const std::array<int, 3>& parameters) const;
    // The fitted coefficient of basis term `term` for resource 0..3 (aluts, registers, dsps,
    // memory_bits): what one unit of that term costs.
    double coefficient(std::size_t resource, std::size_t term) const { return coefficients_.at(resource).at(term); }
    // The largest |fit - Yosys| / Yosys of the ALUTs or registers over the table's rows.
    double max_relative_residual() const { return max_residual_; }

private:
    Basis basis_;
    std::array<std::vector<double>, 4> coefficients_;  // aluts, registers, dsps, memory_bits
    double max_residual_ = 0;
};

}  // namespace orbvp
