// A grain burning from one face: a front moving along the segment at a constant speed.
#pragma once

#include "fem/grain.h"

namespace vmbeam::fem {

/// The face the end-burner burns from.
enum class BurnFace {
  aft,      ///< the front starts at the segment's aft end and moves forward
  forward,  ///< the front starts at the forward end and moves aft
};

/// Uniform propellant m_p per length, burning from one face with a front at constant speed v:
/// x_f(t) = x_aft + v t (aft face) or x_fwd - v t (forward face) until it reaches the other
/// end at t_b = (x_fwd - x_aft) / v. Behind the front the propellant is gone, ahead of it the
/// grain is whole, so m_prop jumps by m_p at x_f: the front is a breakpoint, and the rate is
/// concentrated there, dm_prop/dt = -m_p v delta(x - x_f) (docs/grains.md, Sec. 3).
class EndBurnerGrain final : public Grain {
 public:
  /// Segment ends x_aft < x_fwd, propellant per length (> 0) and front speed (> 0); throws
  /// numerics::ParameterError naming "propellant_mass" or "front_speed".
  EndBurnerGrain(double x_aft, double x_fwd, double propellant_mass, BurnFace face, double front_speed);
  double mass(double x, double t) const override;
  /// mass() at every point with the front found once.
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override;
  /// 0: the whole rate is the front's (point_rate).
  double rate(double x, double t) const override;
  double burnout_time() const override { return (x_fwd_ - x_aft_) / speed_; }
  double next_breakpoint(double x, double t) const override;
  int point_rate_count() const override { return 1; }
  PointRate point_rate(int k, double t) const override;
  /// 0: behind the front the propellant is gone as soon as it moves.
  double depletion_time() const override { return 0.0; }
  /// The front's body coordinate at time t (at the far end after burnout).
  double front(double t) const;

 private:
  double x_aft_, x_fwd_, m_, speed_;
  BurnFace face_;
};

}  // namespace vmbeam::fem
