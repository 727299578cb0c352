#include "fem/end_burner_grain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "numerics/parameter_error.h"

namespace vmbeam::fem {

EndBurnerGrain::EndBurnerGrain(double x_aft, double x_fwd, double propellant_mass, BurnFace face,
                               double front_speed)
    : x_aft_(x_aft), x_fwd_(x_fwd), m_(propellant_mass), speed_(front_speed), face_(face) {
  if (!(x_fwd > x_aft)) throw numerics::ParameterError("x_fwd", x_fwd, "must lie forward of the aft end");
  if (!std::isfinite(propellant_mass) || !(propellant_mass > 0.0))
    throw numerics::ParameterError("propellant_mass", propellant_mass, "must be a finite mass per length > 0");
  if (!std::isfinite(front_speed) || !(front_speed > 0.0))
    throw numerics::ParameterError("front_speed", front_speed, "must be a finite speed > 0");
}

double EndBurnerGrain::front(double t) const {
  const double travelled = std::clamp(t, 0.0, burnout_time()) * speed_;
  return face_ == BurnFace::aft ? std::min(x_aft_ + travelled, x_fwd_) : std::max(x_fwd_ - travelled, x_aft_);
}

double EndBurnerGrain::mass(double x, double t) const {
  if (t <= 0.0) return m_;
  if (t >= burnout_time()) return 0.0;
  const double xf = front(t);
  return (face_ == BurnFace::aft ? x >= xf : x <= xf) ? m_ : 0.0;
}

void EndBurnerGrain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  const std::size_t n = x.size();
  if (t <= 0.0 || t >= burnout_time()) {
    std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n), t <= 0.0 ? m_ : 0.0);
    return;
  }
  const double xf = front(t);
  if (face_ == BurnFace::aft) {
    for (std::size_t i = 0; i < n; ++i) m[i] = x[i] >= xf ? m_ : 0.0;
  } else {
    for (std::size_t i = 0; i < n; ++i) m[i] = x[i] <= xf ? m_ : 0.0;
  }
}

double EndBurnerGrain::rate(double /*x*/, double /*t*/) const { return 0.0; }

PointRate EndBurnerGrain::point_rate(int /*k*/, double t) const {
  // The front consumes m_p per unit length of travel: -m_p v per unit time while it moves.
  const bool burning = t >= 0.0 && t < burnout_time();
  return {front(t), burning ? -m_ * speed_ : 0.0};
}

double EndBurnerGrain::next_breakpoint(double x, double t) const {
  const double xf = front(t);
  return (xf > x && xf > x_aft_ && xf < x_fwd_) ? xf : std::numeric_limits<double>::infinity();
}

}  // namespace vmbeam::fem
