#include "fem/tapered_grain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "numerics/parameter_error.h"

namespace vmbeam::fem {

namespace {

// m_prop at time t > 0 of a point with initial mass m0 and burnout time tb (docs/grains.md G2.2).
double remaining(double m0, double tb, double t) { return t >= tb ? 0.0 : m0 * (1.0 - t / tb); }

}  // namespace

TaperedGrain::TaperedGrain(double x_aft, double x_fwd, double mass_aft, double mass_fwd,
                           double burnout_aft, double burnout_fwd)
    : x_aft_(x_aft), x_fwd_(x_fwd), m_aft_(mass_aft), m_fwd_(mass_fwd), t_aft_(burnout_aft),
      t_fwd_(burnout_fwd) {
  if (!(x_fwd > x_aft)) throw numerics::ParameterError("x_fwd", x_fwd, "must lie forward of the aft end");
  auto non_negative = [](const char* name, double v) {
    if (!std::isfinite(v) || v < 0.0) throw numerics::ParameterError(name, v, "must be a finite mass per length >= 0");
  };
  auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || !(v > 0.0)) throw numerics::ParameterError(name, v, "must be a finite time > 0");
  };
  non_negative("propellant_mass_aft", mass_aft);
  non_negative("propellant_mass_fwd", mass_fwd);
  positive("burnout_time_aft", burnout_aft);
  positive("burnout_time_fwd", burnout_fwd);
}

double TaperedGrain::fraction(double x) const {
  return std::clamp((x - x_aft_) / (x_fwd_ - x_aft_), 0.0, 1.0);
}

double TaperedGrain::mass(double x, double t) const {
  const double s = fraction(x);
  const double m0 = m_aft_ + (m_fwd_ - m_aft_) * s;
  if (t <= 0.0) return m0;
  return remaining(m0, t_aft_ + (t_fwd_ - t_aft_) * s, t);
}

void TaperedGrain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  // The expressions of mass(), so each value is the same double.
  const double length = x_fwd_ - x_aft_;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = std::clamp((x[i] - x_aft_) / length, 0.0, 1.0);
    const double m0 = m_aft_ + (m_fwd_ - m_aft_) * s;
    if (t <= 0.0) {
      m[i] = m0;
      continue;
    }
    m[i] = remaining(m0, t_aft_ + (t_fwd_ - t_aft_) * s, t);
  }
}

namespace {

// m_prop(x, 0) and t_b(x) at each point, as mass() forms them.
class TaperedPointSampler final : public GrainPointSampler {
 public:
  TaperedPointSampler(std::vector<double> m0, std::vector<double> tb) : m0_(std::move(m0)), tb_(std::move(tb)) {}
  std::size_t size() const override { return m0_.size(); }
  void mass_at(double t, std::span<double> m) override {
    const std::size_t n = m0_.size();
    const double* m0 = m0_.data();
    const double* tb = tb_.data();
    double* out = m.data();
    if (t <= 0.0) {
      std::copy(m0, m0 + n, out);
      return;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = remaining(m0[i], tb[i], t);
  }

 private:
  std::vector<double> m0_, tb_;
};

}  // namespace

std::unique_ptr<GrainPointSampler> TaperedGrain::point_sampler(std::vector<double> x) const {
  std::vector<double> m0(x.size()), tb(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = fraction(x[i]);  // mass()'s fraction
    m0[i] = m_aft_ + (m_fwd_ - m_aft_) * s;
    tb[i] = t_aft_ + (t_fwd_ - t_aft_) * s;
  }
  return std::make_unique<TaperedPointSampler>(std::move(m0), std::move(tb));
}

double TaperedGrain::rate(double x, double t) const {
  const double s = fraction(x);
  const double tb = t_aft_ + (t_fwd_ - t_aft_) * s;
  if (t < 0.0 || t >= tb) return 0.0;
  return -(m_aft_ + (m_fwd_ - m_aft_) * s) / tb;
}

double TaperedGrain::mass_profile(double x) const { return m_aft_ + (m_fwd_ - m_aft_) * fraction(x); }

// Only meaningful with t_aft == t_fwd (separable_in_time), where t_b is the common time.
double TaperedGrain::time_factor(double t) const {
  if (t <= 0.0) return 1.0;
  return t >= t_aft_ ? 0.0 : 1.0 - t / t_aft_;
}

double TaperedGrain::time_factor_rate(double t) const {
  return (t < 0.0 || t >= t_aft_) ? 0.0 : -1.0 / t_aft_;
}

double TaperedGrain::burnout_time() const { return std::max(t_aft_, t_fwd_); }

double TaperedGrain::depletion_time() const {
  return std::min(m_aft_, m_fwd_) == 0.0 ? 0.0 : std::min(t_aft_, t_fwd_);
}

double TaperedGrain::next_breakpoint(double x, double t) const {
  constexpr double none = std::numeric_limits<double>::infinity();
  if (t_aft_ == t_fwd_) return none;
  // The point that burns out at t: t_b(x_b) = t.
  const double xb = x_aft_ + (x_fwd_ - x_aft_) * (t - t_aft_) / (t_fwd_ - t_aft_);
  return (xb > x && xb > x_aft_ && xb < x_fwd_) ? xb : none;
}

}  // namespace vmbeam::fem
