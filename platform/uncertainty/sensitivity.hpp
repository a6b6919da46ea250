// What a set of samples says about one figure: its percentiles, and how much of its spread each
// assumption explains.
#pragma once
#include <vector>

namespace orbvp {

// The q-quantile (0..1) of `values`, linear between order statistics (the usual "type 7").
double quantile(std::vector<double> values, double q);

// Standardized regression coefficients of y on the columns of x ([sample][assumption]): the
// least-squares slope of each assumption times its standard deviation over y's. Chosen over
// first-order Sobol' indices because a few dozen Latin hypercube samples give them, and over
// rank correlations because, when the response is near linear, SRC^2 is the share of y's
// variance the assumption explains and the shares add up to r2: r2 is the check (near 1, the
// ranking is trustworthy; far below, the response is not linear in the assumptions and the
// shares explain only r2 of the variance). An assumption that did not vary gets 0.
struct Regression {
    std::vector<double> src;  // per assumption
    double r2 = 0;            // of the linear fit; 0 when y does not vary
    bool y_varies = false;
};
Regression standardized_regression(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

// First-order (main-effect) variance indices of y on each column of x, from the same samples:
// Var(E[y | x_j]) / Var(y), E[y | x_j] estimated as the mean of y in each of sqrt(n) bins of
// equal count along x_j (the "given data" estimator; a Latin hypercube fills each bin evenly).
// Unlike SRC^2 they hold for a response that is not linear (a 1/t, a threshold), which is why the
// ranking falls back on them when the linear fit's r2 is low. Noise alone gives each column about
// (bins - 1) / (n - 1); that bias is subtracted, so an assumption that does not matter reads near
// 0 (clamped to [0, 1]). All 0 when y does not vary.
std::vector<double> first_order_indices(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

}  // namespace orbvp
