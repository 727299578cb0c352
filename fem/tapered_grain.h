// A grain whose propellant per length and burnout time are linear along its segment.
#pragma once

#include "fem/grain.h"

namespace vmbeam::fem {

/// m_prop(x, 0) = m_aft + (m_fwd - m_aft) s and t_b(x) = t_aft + (t_fwd - t_aft) s, with
/// s = (x - x_aft) / (x_fwd - x_aft); each point burns linearly to zero at its own time:
/// m_prop(x, t) = m_prop(x, 0) (1 - t / t_b(x)) for t < t_b(x), then 0. With t_aft = t_fwd
/// every point burns out together (docs/grains.md, Sec. 2). With t_aft != t_fwd the point
/// burning out at time t, x_b(t) with t_b(x_b) = t, is a breakpoint: m_prop has a kink and
/// its rate a jump there.
class TaperedGrain final : public Grain {
 public:
  /// Segment ends x_aft < x_fwd, initial propellant per length at each end (>= 0) and
  /// burnout times at each end (> 0); throws numerics::ParameterError naming
  /// "propellant_mass_aft", "propellant_mass_fwd", "burnout_time_aft" or "burnout_time_fwd".
  TaperedGrain(double x_aft, double x_fwd, double mass_aft, double mass_fwd, double burnout_aft,
               double burnout_fwd);
  double mass(double x, double t) const override;
  /// mass() at every point, inlined: no call per point.
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override;
  /// A sampler that keeps m_prop(x, 0) and t_b(x) at each point: a time costs one
  /// quotient per point (the doubles of mass()).
  std::unique_ptr<GrainPointSampler> point_sampler(std::vector<double> x) const override;
  double rate(double x, double t) const override;
  double burnout_time() const override;
  bool uniform_in_x() const override { return m_aft_ == m_fwd_ && t_aft_ == t_fwd_; }
  /// Separable when every point burns out together: m_prop(x, 0) (1 - t / t_b).
  bool separable_in_time() const override { return t_aft_ == t_fwd_; }
  /// m_prop(x, 0), linear along the segment.
  double mass_profile(double x) const override;
  /// 1 - t / t_b until t_b, then 0 (1 before t = 0).
  double time_factor(double t) const override;
  double time_factor_rate(double t) const override;
  double next_breakpoint(double x, double t) const override;
  double depletion_time() const override;

 private:
  // s in [0, 1] of body coordinate x.
  double fraction(double x) const;

  double x_aft_, x_fwd_, m_aft_, m_fwd_, t_aft_, t_fwd_;
};

}  // namespace vmbeam::fem
