// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's triangular product, which the
// Levenberg-Marquardt solver instantiates: the warning is about Eigen's code, not ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "platform/calibrate/calibration_fit.hpp"

#include <cmath>
#include <limits>
#include <unsupported/Eigen/LevenbergMarquardt>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace orbvp {
namespace {

struct Mapping {
    const std::vector<FitBound>& b;
    Eigen::VectorXd to_p(const Eigen::VectorXd& u) const {
        Eigen::VectorXd p(u.size());
        for (int i = 0; i < u.size(); ++i) p[i] = b[i].min + (b[i].max - b[i].min) * 0.5 * (1 + std::sin(u[i]));
        return p;
    }
    Eigen::VectorXd to_u(const Eigen::VectorXd& p) const {
        Eigen::VectorXd u(p.size());
        for (int i = 0; i < p.size(); ++i)
            u[i] = std::asin(std::clamp(2 * (p[i] - b[i].min) / (b[i].max - b[i].min) - 1, -1.0, 1.0));
        return u;
    }
    // What the platform is run with: integers as integers.
    Eigen::VectorXd runnable(Eigen::VectorXd p) const {
        for (int i = 0; i < p.size(); ++i)
            if (b[i].integer) p[i] = std::round(p[i]);
        return p;
    }
    // Forward-difference step: 0.1 % of the range (the platform's figures move in whole cycles,
    // a smaller step sees only their staircase), at least one for an integer.
    double step(int i) const {
        return b[i].integer ? std::max(1.0, std::round(1e-3 * (b[i].max - b[i].min))) : 1e-3 * (b[i].max - b[i].min);
    }
};

struct Residuals : Eigen::DenseFunctor<double> {
    Residuals(const Mapping& m, int figures, const BatchEvaluator& e, int& count)
        : Eigen::DenseFunctor<double>(int(m.b.size()), std::max<int>(figures, int(m.b.size()))),
          map(m),
          eval(e),
          count(count) {}
    // LM needs at least as many values as unknowns: missing figures are zero (they carry no information).
    Eigen::VectorXd padded(const Eigen::VectorXd& r) const {
        Eigen::VectorXd out = Eigen::VectorXd::Zero(values());
        out.head(r.size()) = r;
        return out;
    }
    int operator()(const Eigen::VectorXd& u, Eigen::VectorXd& f) const {
        f = padded(eval({map.runnable(map.to_p(u))}).front());
        ++count;
        return 0;
    }
    int df(const Eigen::VectorXd& u, Eigen::MatrixXd& jac) const {
        const Eigen::VectorXd p = map.to_p(u);
        std::vector<Eigen::VectorXd> batch{map.runnable(p)};
        std::vector<double> h(p.size());
        for (int i = 0; i < p.size(); ++i) {
            Eigen::VectorXd q = p;
            h[i] = q[i] + map.step(i) <= map.b[i].max ? map.step(i) : -map.step(i);
            q[i] += h[i];
            batch.push_back(map.runnable(q));
        }
        const std::vector<Eigen::VectorXd> r = eval(batch);
        count += int(batch.size());
        jac = Eigen::MatrixXd::Zero(values(), inputs());
        for (int i = 0; i < p.size(); ++i) {
            const double dpdu = 0.5 * (map.b[i].max - map.b[i].min) * std::cos(u[i]);
            jac.col(i) = padded((r[i + 1] - r[0]) / h[i]) * dpdu;
        }
        return 0;
    }
    const Mapping& map;
    const BatchEvaluator& eval;
    int& count;
};

}  // namespace

FitOutcome fit_bounded(const std::vector<FitBound>& bounds, int figures, const BatchEvaluator& evaluate,
                       double max_condition) {
    const int n = int(bounds.size());
    Mapping map{bounds};
    FitOutcome out;
    Eigen::VectorXd p0(n);
    for (int i = 0; i < n; ++i) p0[i] = bounds[i].start;
    // A start on a bound has cos(u) = 0: no gradient. Nudge it inside.
    for (int i = 0; i < n; ++i)
        p0[i] = std::clamp(p0[i], bounds[i].min + 1e-3 * (bounds[i].max - bounds[i].min),
                           bounds[i].max - 1e-3 * (bounds[i].max - bounds[i].min));
    Eigen::VectorXd u = map.to_u(p0);
    Residuals fn(map, figures, evaluate, out.evaluations);
    Eigen::LevenbergMarquardt<Residuals> lm(fn);
    lm.setMaxfev(60 * (n + 1));
    lm.setXtol(1e-9);
    lm.setFtol(1e-12);
    out.lm_status = int(lm.minimize(u));
    out.parameters = map.runnable(map.to_p(u));

    // Residuals and sensitivities at the result, in elasticities: d r / d ln p.
    std::vector<Eigen::VectorXd> batch{out.parameters};
    std::vector<double> h(n);
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd q = out.parameters;
        h[i] = q[i] + map.step(i) <= bounds[i].max ? map.step(i) : -map.step(i);
        q[i] += h[i];
        batch.push_back(q);
    }
    const std::vector<Eigen::VectorXd> r = evaluate(batch);
    out.evaluations += int(batch.size());
    out.residuals = r[0];
    Eigen::MatrixXd j(figures, n);
    for (int i = 0; i < n; ++i) {
        const double scale =
            std::abs(out.parameters[i]) > 0 ? std::abs(out.parameters[i]) : bounds[i].max - bounds[i].min;
        j.col(i) = (r[i + 1] - r[0]) / h[i] * scale;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    const double smax = s.size() ? s.maxCoeff() : 0;
    const double smin = figures >= n && s.size() ? s.minCoeff() : 0;
    out.condition_number = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd& v = svd.matrixV();
    for (int k = 0; k < n; ++k) {
        const double sk = k < s.size() ? s[k] : 0;
        if (smax > 0 && sk * max_condition >= smax) continue;
        WeakDirection d;
        d.singular_value = sk;
        for (int i = 0; i < n; ++i)
            if (std::abs(v(i, k)) >= 0.1) d.parameters.push_back({bounds[i].key, v(i, k)});
        out.directions.push_back(d);
    }
    out.identifiable = figures >= n && out.directions.empty();
    if (figures < n) out.why = std::to_string(figures) + " measured figures for " + std::to_string(n) + " parameters";
    else if (!out.directions.empty())
        out.why =
            "the figures cannot tell some parameters apart (condition number " +
            (std::isfinite(out.condition_number) ? std::to_string(out.condition_number) : std::string("infinite")) +
            " above " + std::to_string(max_condition) + "): they move the measured figures the same way, or not at all";
    return out;
}

}  // namespace orbvp
