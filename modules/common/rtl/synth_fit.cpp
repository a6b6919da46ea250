#include "modules/common/rtl/synth_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace orbvp {
namespace {

double resource(const SynthResult& r, std::size_t k) {
    const double v[4] = {r.aluts, r.registers, r.dsps, r.memory_bits};
    return v[k];
}

}  // namespace

SynthFit::SynthFit(const std::vector<SynthResult>& rows, Basis basis) : basis_(std::move(basis)) {
    if (rows.empty()) throw std::logic_error("synthesis fit: the Yosys table has no rows");
    const Eigen::Index terms = Eigen::Index(basis_(rows.front().parameters).size());
    if (Eigen::Index(rows.size()) < terms) throw std::logic_error("synthesis fit: fewer table rows than basis terms");
    Eigen::MatrixXd a(Eigen::Index(rows.size()), terms);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::vector<double> b = basis_(rows[i].parameters);
        for (Eigen::Index j = 0; j < terms; ++j) a(Eigen::Index(i), j) = b[std::size_t(j)];
    }
    if (a.colPivHouseholderQr().rank() < terms)
        throw std::logic_error("synthesis fit: the table's points do not determine the basis");
    // Relative residuals: each row weighted by 1 / its value, so that a small point (T = 1 of
    // a 32-lane table) counts as much as a large one.
    for (std::size_t k = 0; k < 4; ++k) {
        Eigen::MatrixXd aw = a;
        Eigen::VectorXd y(a.rows());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const double w = 1.0 / std::max(1.0, resource(rows[i], k));
            aw.row(Eigen::Index(i)) *= w;
            y[Eigen::Index(i)] = resource(rows[i], k) * w;
        }
        const Eigen::VectorXd c = aw.colPivHouseholderQr().solve(y);
        coefficients_[k].assign(c.data(), c.data() + c.size());
    }
    for (const SynthResult& r : rows) {
        const SynthResult f = at(r.parameters);
        for (std::size_t k = 0; k < 2; ++k)
            if (resource(r, k) > 0)
                max_residual_ = std::max(max_residual_, std::abs(resource(f, k) - resource(r, k)) / resource(r, k));
    }
}

SynthResult SynthFit::at(const std::array<int, 3>& parameters) const {
    const std::vector<double> b = basis_(parameters);
    double v[4] = {};
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t j = 0; j < b.size(); ++j) v[k] += coefficients_[k][j] * b[j];
    for (double& x : v) x = std::max(0.0, std::round(x));  // cells are whole
    return {parameters, v[0], v[1], v[2], v[3]};
}

}  // namespace orbvp
