#include "dynamics/series/dormand_prince.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "numerics/number_text.h"

namespace vmbeam::series {

namespace {

// Dormand & Prince (1980), RK5(4)7M; Hairer, Norsett & Wanner (1993), Table 5.2.
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                 a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0,
                 b6 = 11.0 / 84.0;
// b (fifth order) minus b* (fourth order): the local error estimate.
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                 e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;

}  // namespace

DormandPrince::DormandPrince(Rhs f, double t0, Eigen::VectorXd y0, AdaptiveOptions options, double h0)
    : f_(std::move(f)), t_(t0), y_(std::move(y0)), opt_(std::move(options)) {
  const Eigen::Index n = y_.size();
  if (opt_.scale.size() != 0 && opt_.scale.size() != n) {
    throw std::invalid_argument("DormandPrince: scale has " + std::to_string(opt_.scale.size()) +
                                " entries for a state of " + std::to_string(n));
  }
  if (opt_.scale.size() == 0) opt_.scale = Eigen::VectorXd::Zero(n);
  if (!(opt_.rtol > 0.0 && opt_.rtol < 1.0)) {
    throw std::invalid_argument("DormandPrince: rtol = " + numerics::number_text(opt_.rtol) + " must lie in (0, 1)");
  }
  for (Eigen::VectorXd* v : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &ytmp_, &ynew_, &err_}) v->setZero(n);
  f_(t_, y_, k1_);
  ++stats_.evaluations;
  h_ = h0 > 0.0 ? h0 : initial_step();
}

double DormandPrince::error_norm(const Eigen::VectorXd& err, const Eigen::VectorXd& y_new) const {
  double sum = 0.0;
  const Eigen::Index n = err.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sc = opt_.rtol * (opt_.scale[i] + std::max(std::abs(y_[i]), std::abs(y_new[i])));
    const double r = err[i] / (sc + std::numeric_limits<double>::min());
    sum += r * r;
  }
  return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

double DormandPrince::initial_step() {
  // Hairer et al. (1993), Sec. II.4, "Starting step size", with the norm of error_norm.
  const double d0 = error_norm(y_, y_);
  const double d1 = error_norm(k1_, y_);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, opt_.h_max);
  ytmp_ = y_ + h0 * k1_;
  f_(t_ + h0, ytmp_, k2_);
  ++stats_.evaluations;
  const double d2 = error_norm(k2_ - k1_, y_) / h0;
  const double m = std::max(d1, d2);
  const double h1 = m <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / m, 1.0 / 5.0);
  return std::min({100.0 * h0, h1, opt_.h_max});
}

void DormandPrince::restart() {
  f_(t_, y_, k1_);
  ++stats_.evaluations;
  ++stats_.restarts;
}

void DormandPrince::advance_to(double t_target) {
  if (t_target < t_) {
    throw std::invalid_argument("DormandPrince: t = " + numerics::number_text(t_target) + " is before the current time " +
                                numerics::number_text(t_));
  }
  while (t_ < t_target) {
    if (stats_.steps + stats_.rejected >= opt_.max_steps) {
      throw std::runtime_error("DormandPrince: more than " + std::to_string(opt_.max_steps) + " steps to t = " +
                               numerics::number_text(t_target));
    }
    double h = std::min(h_, opt_.h_max);
    bool last = false;
    // Land on the target; a remainder below 1e-12 of it is absorbed in this step.
    if (t_ + h >= t_target * (1.0 - 1e-14) || t_ + h >= t_target - 1e-12 * std::abs(t_target)) {
      h = t_target - t_;
      last = true;
    }
    if (!(h > 0.0) || t_ + h == t_) {
      throw std::runtime_error("DormandPrince: the step size underflowed at t = " + numerics::number_text(t_));
    }
    ytmp_ = y_ + h * a21 * k1_;
    f_(t_ + c2 * h, ytmp_, k2_);
    ytmp_ = y_ + h * (a31 * k1_ + a32 * k2_);
    f_(t_ + c3 * h, ytmp_, k3_);
    ytmp_ = y_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    f_(t_ + c4 * h, ytmp_, k4_);
    ytmp_ = y_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    f_(t_ + c5 * h, ytmp_, k5_);
    ytmp_ = y_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    f_(t_ + h, ytmp_, k6_);
    ynew_ = y_ + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
    f_(t_ + h, ynew_, k7_);
    stats_.evaluations += 6;
    err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const double en = error_norm(err_, ynew_);
    if (!std::isfinite(en)) {
      throw std::runtime_error("DormandPrince: the solution is not finite at t = " + numerics::number_text(t_));
    }
    const double factor = std::clamp(0.9 * std::pow(std::max(en, 1e-10), -0.2), 0.2, 5.0);
    if (en <= 1.0) {
      t_ = last ? t_target : t_ + h;
      y_.swap(ynew_);
      k1_.swap(k7_);  // first same as last
      ++stats_.steps;
      // A step cut short to land on the target does not shrink the next proposal.
      h_ = last ? std::max(h_, h * factor) : h * factor;
    } else {
      ++stats_.rejected;
      h_ = h * std::min(1.0, factor);
    }
  }
}

}  // namespace vmbeam::series
