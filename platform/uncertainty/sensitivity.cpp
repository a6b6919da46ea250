#include "platform/uncertainty/sensitivity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orbvp {

double quantile(std::vector<double> values, double q) {
    if (values.empty()) throw std::logic_error("quantile of no values");
    std::sort(values.begin(), values.end());
    const double pos = q * double(values.size() - 1);
    const std::size_t i = std::size_t(std::floor(pos));
    if (i + 1 >= values.size()) return values.back();
    return values[i] + (pos - double(i)) * (values[i + 1] - values[i]);
}

namespace {

double sd(const Eigen::VectorXd& v) {
    const double n = double(v.size());
    return n > 1 ? std::sqrt((v.array() - v.mean()).square().sum() / (n - 1)) : 0.0;
}

}  // namespace

Regression standardized_regression(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
    const std::size_t n = y.size(), k = x.empty() ? 0 : x.front().size();
    Regression r;
    r.src.assign(k, 0.0);
    Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y.data(), Eigen::Index(n));
    const double sy = sd(yv);
    r.y_varies = sy > 1e-12 * std::max(1.0, std::abs(yv.mean()));
    if (!r.y_varies || n < 3) return r;
    // Each varying assumption standardized, then a least-squares fit with an intercept; the
    // minimum-norm solution when there are fewer samples than assumptions.
    std::vector<std::size_t> used;
    std::vector<double> sx;
    for (std::size_t j = 0; j < k; ++j) {
        Eigen::VectorXd c = Eigen::VectorXd::Zero(Eigen::Index(n));
        for (std::size_t i = 0; i < n; ++i) c[Eigen::Index(i)] = x[i][j];
        if (const double s = sd(c); s > 0) {
            used.push_back(j);
            sx.push_back(s);
        }
    }
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(used.size() + 1));
    for (std::size_t i = 0; i < n; ++i) {
        a(Eigen::Index(i), 0) = 1.0;
        for (std::size_t u = 0; u < used.size(); ++u) a(Eigen::Index(i), Eigen::Index(u + 1)) = x[i][used[u]] / sx[u];
    }
    const Eigen::VectorXd ys = yv / sy;
    const Eigen::VectorXd b = a.completeOrthogonalDecomposition().solve(ys);
    for (std::size_t u = 0; u < used.size(); ++u) r.src[used[u]] = b[Eigen::Index(u + 1)];
    const Eigen::VectorXd residual = ys - a * b;
    r.r2 = std::max(0.0, 1.0 - residual.squaredNorm() / (ys.array() - ys.mean()).square().sum());
    return r;
}

namespace {

std::size_t bins_for(std::size_t n) { return std::max<std::size_t>(2, std::size_t(std::sqrt(double(n)))); }

// Per sample, the mean of y over the samples in its bin of column j (bins of equal count along x_j).
std::vector<double> bin_means(const std::vector<std::vector<double>>& x, const std::vector<double>& y, std::size_t j) {
    const std::size_t n = y.size(), bins = bins_for(n);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a][j] < x[b][j]; });
    std::vector<double> m(n);
    for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t from = b * n / bins, to = (b + 1) * n / bins;
        double sum = 0;
        for (std::size_t i = from; i < to; ++i) sum += y[order[i]];
        for (std::size_t i = from; i < to; ++i) m[order[i]] = sum / double(to - from);
    }
    return m;
}

}  // namespace

std::vector<double> first_order_indices(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
    const std::size_t n = y.size(), k = x.empty() ? 0 : x.front().size();
    std::vector<double> s(k, 0.0);
    if (n < 4) return s;
    double mean = 0, var = 0;
    for (double v : y) mean += v / double(n);
    for (double v : y) var += (v - mean) * (v - mean);
    if (var <= 1e-24 * std::max(1.0, mean * mean) * double(n)) return s;
    const double noise = double(bins_for(n) - 1) / double(n - 1);
    for (std::size_t j = 0; j < k; ++j) {
        double between = 0;
        for (double m : bin_means(x, y, j)) between += (m - mean) * (m - mean);
        s[j] = std::clamp((between / var - noise) / (1 - noise), 0.0, 1.0);
    }
    return s;
}

}  // namespace orbvp
