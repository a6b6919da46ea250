// Bounded nonlinear least squares for `orbvp calibrate`: Levenberg-Marquardt (Eigen's
// unsupported module) on parameters mapped into their bounds (p = lo + (hi - lo)(1 + sin u)/2),
// forward-difference Jacobians evaluated as one batch (the points run in parallel), integer
// parameters rounded at the end. Identifiability from the SVD of the Jacobian in elasticities
// (d relative residual / d ln p): fewer figures than parameters, a singular value below
// s_max / max_condition, or a parameter that moves nothing is reported with the parameters of
// each such direction, never as a confident fit.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace orbvp {

struct FitBound {
    std::string key;
    double min = 0, max = 1, start = 0.5;
    bool integer = false;
};

// Residuals (one per measured figure) at each parameter vector of the batch.
using BatchEvaluator = std::function<std::vector<Eigen::VectorXd>(const std::vector<Eigen::VectorXd>&)>;

struct WeakDirection {
    double singular_value = 0;
    std::vector<std::pair<std::string, double>> parameters;  // key, weight in the direction (|w| >= 0.1)
};

struct FitOutcome {
    Eigen::VectorXd parameters;   // fitted, integers rounded
    Eigen::VectorXd residuals;    // at the fitted parameters
    double condition_number = 0;  // infinity when rank-deficient
    bool identifiable = false;
    std::string why;  // when not identifiable
    std::vector<WeakDirection> directions;
    int evaluations = 0;  // parameter vectors evaluated
    int lm_status = 0;
};

FitOutcome fit_bounded(const std::vector<FitBound>& bounds, int figures, const BatchEvaluator& evaluate,
                       double max_condition);

}  // namespace orbvp
