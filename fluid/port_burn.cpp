#include "fluid/port_burn.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "fluid/chamber_flow.h"
#include "fluid/input_check.h"

namespace vmbeam::fluid {

namespace {

constexpr double kPi = std::numbers::pi;

bool aft_burns(BurnEnds e) { return e == BurnEnds::aft || e == BurnEnds::both; }
bool fwd_burns(BurnEnds e) { return e == BurnEnds::forward || e == BurnEnds::both; }

// Simpson's rule on [a, b]: exact for the quadratics integrated here (products of two
// linear interpolants).
template <class F>
double simpson(F&& f, double a, double b) {
  if (!(b > a)) return 0.0;
  return (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
}

}  // namespace

double ideal_characteristic_velocity(const GasProperties& gas) {
  validate(gas);
  const double g = gas.gamma;
  return std::sqrt(gas.R * gas.chamber_temperature / g) * std::pow(0.5 * (g + 1.0), 0.5 * (g + 1.0) / (g - 1.0));
}

double equilibrium_pressure(double a, double n, double rho, double A_b, double c_star, double A_T) {
  detail::require_positive("rate_coefficient", a);
  detail::require_non_negative("pressure_exponent", n);
  if (!(n < 1.0)) detail::fail("pressure_exponent", n, "must be < 1: with n >= 1 the chamber has no stable equilibrium");
  detail::require_positive("density", rho);
  detail::require_non_negative("burning_area", A_b);
  detail::require_positive("characteristic_velocity", c_star);
  detail::require_positive("throat_area", A_T);
  if (A_b == 0.0) return 0.0;
  // Mass made rho_p A_b a p^n equals the throat's p A_T / c* (G4.9).
  return std::pow(a * rho * A_b * c_star / A_T, 1.0 / (1.0 - n));
}

PortBurn::PortBurn(const PortGrainGeometry& grain, const GasProperties& gas, double throat_area,
                   double characteristic_velocity, std::shared_ptr<const PressureHistory> pressure,
                   const PortBurnOptions& options)
    : g_(grain), gas_(gas), A_T_(throat_area), c_star_(characteristic_velocity), pressure_(std::move(pressure)),
      opt_(options) {
  validate(gas_);
  detail::require_finite("x_aft", g_.x_aft);
  detail::require_finite("x_fwd", g_.x_fwd);
  if (!(g_.x_fwd > g_.x_aft)) detail::fail("x_fwd", g_.x_fwd, "must exceed {0}", std::nullopt, {detail::related("x_aft", g_.x_aft)});
  detail::require_positive("outer_radius", g_.outer_radius);
  detail::require_positive("port_radius", g_.port_radius);
  if (!(g_.port_radius < g_.outer_radius))
    detail::fail("port_radius", g_.port_radius, "must be less than {0} (the web would be empty)", std::nullopt,
                 {detail::related("outer_radius", g_.outer_radius)});
  detail::require_positive("density", g_.density);
  detail::require_positive("rate_coefficient", g_.rate_coefficient);
  detail::require_non_negative("pressure_exponent", g_.pressure_exponent);
  if (!(g_.pressure_exponent < 1.0))
    detail::fail("pressure_exponent", g_.pressure_exponent,
                 "must be < 1: with n >= 1 the chamber pressure has no stable equilibrium with the throat");
  detail::require_positive("throat_area", A_T_);
  detail::require_positive("characteristic_velocity", c_star_);
  if (opt_.stations < 1 || opt_.stations > 100000)
    detail::fail_text("stations", std::to_string(opt_.stations), "must lie in 1 to 100000");
  if (opt_.steps_per_burn < 10 || opt_.steps_per_burn > 10000000)
    detail::fail_text("steps_per_burn", std::to_string(opt_.steps_per_burn), "must lie in 10 to 10000000");
  if (!opt_.station_points.empty()) {
    stations_ = opt_.station_points;
    const double tol = 1e-12 * (g_.x_fwd - g_.x_aft);
    if (stations_.size() < 2 || std::abs(stations_.front() - g_.x_aft) > tol || std::abs(stations_.back() - g_.x_fwd) > tol)
      detail::fail_text("stations", std::to_string(stations_.size()) + " points", "must run from x_aft to x_fwd");
    stations_.front() = g_.x_aft;
    stations_.back() = g_.x_fwd;
    for (std::size_t j = 1; j < stations_.size(); ++j)
      if (!(stations_[j] > stations_[j - 1])) detail::fail("stations", stations_[j], "must increase strictly", j);
    return;
  }
  const int N = opt_.stations;
  stations_.resize(N + 1);
  const double h = (g_.x_fwd - g_.x_aft) / N;
  for (int j = 0; j <= N; ++j) stations_[j] = j == N ? g_.x_fwd : g_.x_aft + j * h;
}

double PortBurn::propellant_mass(const std::vector<double>& r, double s_a, double s_f) const {
  const double R = g_.outer_radius;
  double m = 0.0;
  for (std::size_t j = 0; j + 1 < stations_.size(); ++j) {
    const double x0 = stations_[j], x1 = stations_[j + 1];
    double lo = std::max(x0, s_a), hi = std::min(x1, s_f);
    if (!(hi > lo)) continue;
    auto rad = [&](double x) { return r[j] + (r[j + 1] - r[j]) * (x - x0) / (x1 - x0); };
    // Where r >= R the web is gone: integrate up to the crossing only (G4.3).
    if (r[j] >= R && r[j + 1] >= R) continue;
    if ((r[j] - R) * (r[j + 1] - R) < 0.0) {
      const double xc = x0 + (R - r[j]) / (r[j + 1] - r[j]) * (x1 - x0);
      if (r[j] < R) hi = std::min(hi, xc);
      else lo = std::max(lo, xc);
    }
    m += simpson([&](double x) { const double q = rad(x); return R * R - q * q; }, lo, hi);
  }
  return g_.density * kPi * m;
}

PortBoreState PortBurn::bore(double t, const std::vector<double>& r, double s_a, double s_f, double guess) const {
  const std::size_t n1 = stations_.size();
  const int N = static_cast<int>(n1) - 1;
  const double R = g_.outer_radius, a = g_.rate_coefficient, n = g_.pressure_exponent, rho = g_.density;
  const bool faces_apart = s_f > s_a;
  auto reff_at = [&](int j) {
    const double x = stations_[j];
    return (x >= s_a && x <= s_f) ? std::min(r[j], R) : R;
  };
  auto radius_at = [&](double x) {
    const auto it = std::upper_bound(stations_.begin(), stations_.end(), x);
    const int j = std::clamp(static_cast<int>(it - stations_.begin()) - 1, 0, N - 1);
    const double f = std::clamp((x - stations_[j]) / (stations_[j + 1] - stations_[j]), 0.0, 1.0);
    return std::min(R, (1.0 - f) * r[j] + f * r[j + 1]);
  };
  // The burning part of interval j: [lo, hi], inside the faces, where r < R.
  auto burning_part = [&](int j, double& lo, double& hi) {
    const double x0 = stations_[j], x1 = stations_[j + 1];
    lo = std::max(x0, s_a);
    hi = std::min(x1, s_f);
    if (r[j] >= R && r[j + 1] >= R) { hi = lo; return; }
    if ((r[j] - R) * (r[j + 1] - R) < 0.0) {
      const double xc = x0 + (R - r[j]) / (r[j + 1] - r[j]) * (x1 - x0);
      if (r[j] < R) hi = std::min(hi, xc);
      else lo = std::max(lo, xc);
    }
  };
  auto lin = [&](int j, const double* v, double x) {
    return v[j] + (v[j + 1] - v[j]) * (x - stations_[j]) / (stations_[j + 1] - stations_[j]);
  };
  const double face_area_fwd = (fwd_burns(g_.ends) && faces_apart) ? kPi * (R * R - std::pow(radius_at(s_f), 2)) : 0.0;
  const double face_area_aft_geom = (aft_burns(g_.ends) && faces_apart) ? kPi * (R * R - std::pow(radius_at(s_a), 2)) : 0.0;

  PortBoreState s;
  s.pressure.assign(n1, 0.0);
  s.mass_flow.assign(n1, 0.0);
  s.radius_rate.assign(n1, 0.0);
  // The burning surface (G4.2): the port's 2 pi r over its burning parts and the faces.
  double A_b = face_area_fwd + face_area_aft_geom;
  for (int j = 0; j < N; ++j) {
    double lo, hi;
    burning_part(j, lo, hi);
    A_b += 2.0 * kPi * simpson([&](double x) { return lin(j, r.data(), x); }, lo, hi);
  }
  s.burning_area = A_b;

  // The bore for chamber pressure pc, marched from the head end (G4.4-G4.7).
  auto march = [&](double pc, PortBoreState& out) {
    auto local = [&](double mdot, double area) -> double {
      if (!opt_.bore_pressure_drop || pc <= 0.0) return pc;
      const std::optional<double> ratio = pressure_ratio_from_mass_flow(mdot, area, pc, gas_);
      if (!ratio)
        detail::fail("port_radius", g_.port_radius,
                     "the bore flow chokes at t = " + numerics::number_text(t) +
                         " (the gas made forward of a section exceeds the sonic flow of its port, 4.12); "
                         "a larger port or a smaller burn rate is needed");
      return pc * *ratio;
    };
    out.chamber_pressure = pc;
    const double rate_head = a * std::pow(pc, n);
    out.face_rate_fwd = (fwd_burns(g_.ends) && faces_apart) ? -rate_head : 0.0;
    const double Q_f = rho * face_area_fwd * rate_head;
    out.pressure[N] = pc;
    out.mass_flow[N] = 0.0;
    out.radius_rate[N] = rate_head;
    out.face_rate_aft = 0.0;
    double Q_a = 0.0;
    for (int j = N - 1; j >= 0; --j) {
      const double x0 = stations_[j], x1 = stations_[j + 1];
      double base = out.mass_flow[j + 1];
      if (fwd_burns(g_.ends) && faces_apart && s_f > x0 && s_f <= x1) base += Q_f;
      const bool aft_face_here = aft_burns(g_.ends) && faces_apart && s_a >= x0 && (s_a < x1 || (j == N - 1 && s_a <= x1));
      double lo, hi;
      burning_part(j, lo, hi);
      const double area_j = kPi * std::pow(reff_at(j), 2);
      out.radius_rate[j] = out.radius_rate[j + 1];  // predictor; one corrector (Heun) below
      for (int pass = 0; pass < 2; ++pass) {
        const double I = 2.0 * kPi * rho *
                         simpson([&](double x) { return lin(j, r.data(), x) * lin(j, out.radius_rate.data(), x); }, lo, hi);
        double mdot = base + I;
        if (aft_face_here) {
          // The aft face sees the gas made forward of it; its own gas leaves aft.
          const double p_face = local(mdot, kPi * std::pow(radius_at(s_a), 2));
          out.face_rate_aft = a * std::pow(p_face, n);
          Q_a = rho * face_area_aft_geom * out.face_rate_aft;
          mdot += Q_a;
        }
        out.mass_flow[j] = mdot;
        out.pressure[j] = local(mdot, area_j);
        out.radius_rate[j] = a * std::pow(out.pressure[j], n);
      }
    }
    out.nozzle_mass_flow = out.mass_flow[0];
    const double ratio = pc > 0.0 ? out.pressure[0] / pc : 1.0;
    const double g = gas_.gamma;
    out.nozzle_mach = ratio < 1.0 ? mach_from_pressure_ratio(ratio, g) : 0.0;
    // Stagnation pressure at the nozzle entrance (isentropic relation at the local Mach).
    out.nozzle_stagnation_pressure =
        out.pressure[0] * std::pow(1.0 + 0.5 * (g - 1.0) * out.nozzle_mach * out.nozzle_mach, g / (g - 1.0));
  };

  if (pressure_) {
    march(pressure_->value(t), s);
    return s;
  }
  // Equilibrium (G4.8): p_c with A_T p_0N / c* = Mdot_N. Mdot_N ~ p_c^n and p_0N ~ p_c, so
  // the update p <- p (c* Mdot_N / (A_T p_0N))^(1/(1-n)) is exact in one step without the
  // bore's pressure drop and contracts fast with it.
  if (A_b <= 0.0) {
    // Nothing burns: no gas, no pressure. The radii and faces keep regressing at the last
    // pressure (guess), a fictitious continuation that makes r(t) C^1 through burnout, so
    // the time interpolation and the RK4 stages across it stay accurate (G4.10).
    march(guess, s);
    s.chamber_pressure = 0.0;
    s.nozzle_mass_flow = 0.0;
    s.nozzle_stagnation_pressure = 0.0;
    s.nozzle_mach = 0.0;
    std::fill(s.mass_flow.begin(), s.mass_flow.end(), 0.0);
    std::fill(s.pressure.begin(), s.pressure.end(), 0.0);
    return s;
  }
  double p = guess > 0.0 ? guess : equilibrium_pressure(a, n, rho, A_b, c_star_, A_T_);
  if (!std::isfinite(p))
    detail::fail("pressure_exponent", n,
                 "the equilibrium pressure (a rho_p A_b c* / A_T)^(1/(1-n)) is not a finite number for this grain");
  for (int k = 0; k < 100; ++k) {
    march(p, s);
    if (!(s.nozzle_mass_flow > 0.0)) break;
    const double p_new = p * std::pow(c_star_ * s.nozzle_mass_flow / (A_T_ * s.nozzle_stagnation_pressure), 1.0 / (1.0 - n));
    const bool done = std::abs(p_new - p) <= 1e-14 * p;
    p = p_new;
    if (done) break;
  }
  march(p, s);
  return s;
}

PortBurnHistory PortBurn::integrate() const {
  const std::size_t n1 = stations_.size();
  const double R = g_.outer_radius;
  // State: the station radii, then the aft and forward face positions.
  std::vector<double> y(n1 + 2, g_.port_radius);
  y[n1] = g_.x_aft;
  y[n1 + 1] = g_.x_fwd;
  std::vector<double> r(n1), k1(n1 + 2), k2(n1 + 2), k3(n1 + 2), k4(n1 + 2), tmp(n1 + 2);
  double p_guess = 0.0;
  auto rhs = [&](double t, const std::vector<double>& state, std::vector<double>& dy, PortBoreState* keep) {
    std::copy(state.begin(), state.begin() + static_cast<std::ptrdiff_t>(n1), r.begin());
    PortBoreState b = bore(t, r, state[n1], state[n1 + 1], p_guess);
    if (b.chamber_pressure > 0.0) p_guess = b.chamber_pressure;
    for (std::size_t j = 0; j < n1; ++j) dy[j] = b.radius_rate[j];
    dy[n1] = b.face_rate_aft;
    dy[n1 + 1] = b.face_rate_fwd;
    if (keep) *keep = std::move(b);
  };

  PortBurnHistory h;
  h.stations = stations_;
  PortBoreState b0;
  rhs(0.0, y, k1, &b0);
  // The step: the web time at the fastest initial rate (or at the history's peak pressure
  // when the given pressure starts from zero), and the faces' time to meet.
  double rate = *std::max_element(k1.begin(), k1.begin() + static_cast<std::ptrdiff_t>(n1));
  if (!(rate > 0.0) && pressure_) rate = g_.rate_coefficient * std::pow(pressure_->peak(), g_.pressure_exponent);
  if (!(rate > 0.0))
    detail::fail("chamber_pressure", pressure_ ? pressure_->peak() : 0.0, "the port grain does not burn (no pressure)");
  double t_est = (R - g_.port_radius) / rate;
  const int faces = (aft_burns(g_.ends) ? 1 : 0) + (fwd_burns(g_.ends) ? 1 : 0);
  if (faces > 0) t_est = std::min(t_est, (g_.x_fwd - g_.x_aft) / (faces * rate));
  h.dt = t_est / opt_.steps_per_burn;
  const long max_steps = 50L * opt_.steps_per_burn;

  auto push = [&](double t, const std::vector<double>& state, const std::vector<double>& dy, const PortBoreState& b) {
    h.times.push_back(t);
    h.radius.insert(h.radius.end(), state.begin(), state.begin() + static_cast<std::ptrdiff_t>(n1));
    h.radius_rate.insert(h.radius_rate.end(), dy.begin(), dy.begin() + static_cast<std::ptrdiff_t>(n1));
    h.face_aft.push_back(state[n1]);
    h.face_aft_rate.push_back(dy[n1]);
    h.face_fwd.push_back(state[n1 + 1]);
    h.face_fwd_rate.push_back(dy[n1 + 1]);
    h.chamber_pressure.push_back(b.chamber_pressure);
    h.nozzle_mass_flow.push_back(b.nozzle_mass_flow);
  };
  push(0.0, y, k1, b0);
  const double m0 = propellant_mass(y, y[n1], y[n1 + 1]);
  const double dt = h.dt;
  for (long i = 0;; ++i) {
    if (i >= max_steps) {
      detail::fail("chamber_pressure", pressure_ ? pressure_->value(i * dt) : h.chamber_pressure.back(),
                   "the port grain is not burned out by t = " + numerics::number_text(i * dt) +
                       " (50 times the web time at ignition)");
    }
    const double t = i * dt;
    // Classical RK4 (Kutta 1901); k1 is the rate at the row just stored.
    for (std::size_t q = 0; q < y.size(); ++q) tmp[q] = y[q] + 0.5 * dt * k1[q];
    rhs(t + 0.5 * dt, tmp, k2, nullptr);
    for (std::size_t q = 0; q < y.size(); ++q) tmp[q] = y[q] + 0.5 * dt * k2[q];
    rhs(t + 0.5 * dt, tmp, k3, nullptr);
    for (std::size_t q = 0; q < y.size(); ++q) tmp[q] = y[q] + dt * k3[q];
    rhs(t + dt, tmp, k4, nullptr);
    for (std::size_t q = 0; q < y.size(); ++q) y[q] += dt / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
    PortBoreState b;
    rhs(t + dt, y, k1, &b);
    const double m = propellant_mass(y, y[n1], y[n1 + 1]);
    // Burned out: nothing left, or (under an equilibrium pressure that falls with the
    // burning surface, G4.11) a sliver below 1e-12 of the initial mass, which is taken as
    // burned in this last step.
    if (m <= 1e-12 * m0 || !(y[n1 + 1] > y[n1])) {
      if (m > 0.0)
        for (std::size_t j = 0; j < n1; ++j) y[j] = std::max(y[j], R);
      if (!pressure_) b.chamber_pressure = 0.0;
      b.nozzle_mass_flow = 0.0;
      push(t + dt, y, k1, b);
      h.burned_out = true;
      break;
    }
    push(t + dt, y, k1, b);
  }
  return h;
}

}  // namespace vmbeam::fluid
