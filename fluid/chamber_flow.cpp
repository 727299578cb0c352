#include "fluid/chamber_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "numerics/gauss_legendre.h"
#include "fluid/input_check.h"

namespace vmbeam::fluid {

ChamberFlowProfile::ChamberFlowProfile(std::function<double(double)> burn_rate,
                                       std::vector<double> stations, int gauss_points,
                                       std::vector<std::pair<double, double>> point_sources)
    : burn_rate_(std::move(burn_rate)), stations_(std::move(stations)), gauss_points_(gauss_points),
      point_sources_(std::move(point_sources)) {
  for (std::size_t i = 0; i < point_sources_.size(); ++i) {
    detail::require_finite("point_sources", point_sources_[i].first, i);
    detail::require_non_negative("point_sources", point_sources_[i].second, i);
  }
  if (!burn_rate_) detail::fail_text("burn_rate", "", "no burn-rate function given");
  numerics::gauss_legendre(gauss_points_);  // validates gauss_points
  if (stations_.size() < 2)
    detail::fail_text("stations", std::to_string(stations_.size()) + " stations",
                      "the chamber needs at least two stations");
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    detail::require_finite("stations", stations_[i], i);
    if (i > 0 && !(stations_[i] > stations_[i - 1]))
      detail::fail("stations", stations_[i], "stations must be strictly increasing ({0})", i,
                   {detail::related("stations", stations_[i - 1], i - 1)});
  }
  // Cumulative from the closed end (4.1): Mdot(x_n) = 0, Mdot(x_i) = Mdot(x_{i+1}) + segment.
  station_mass_flow_.assign(stations_.size(), 0.0);
  for (std::size_t i = stations_.size() - 1; i-- > 0;)
    station_mass_flow_[i] = station_mass_flow_[i + 1] + segment_integral(stations_[i], stations_[i + 1]);
  for (std::size_t i = 0; i < stations_.size(); ++i) station_mass_flow_[i] += point_flow_forward_of(stations_[i]);
}

double ChamberFlowProfile::point_flow_forward_of(double x) const {
  double q = 0.0;
  for (const auto& [xs, rate] : point_sources_)
    if (xs > x) q += rate;
  return q;
}

double ChamberFlowProfile::burn_rate_at(double x) const {
  const double q = burn_rate_(x);
  if (!std::isfinite(q) || q < 0.0)
    detail::fail("burn_rate", q, "the burn rate per unit length must be finite and >= 0 (at {0})",
                 std::nullopt, {detail::related("x", x)});
  return q;
}

double ChamberFlowProfile::segment_integral(double a, double b) const {
  return numerics::integrate([this](double x) { return burn_rate_at(x); }, a, b,
                             numerics::gauss_legendre(gauss_points_));
}

double ChamberFlowProfile::mass_flow(double x) const {
  const double tol = 1e-12 * length();
  if (!(x >= stations_.front() - tol && x <= stations_.back() + tol))
    detail::fail("x", x,
                 "outside the chamber [" + numerics::number_text(stations_.front()) + ", " +
                     numerics::number_text(stations_.back()) + "]");
  x = std::clamp(x, stations_.front(), stations_.back());
  // Interval [x_i, x_{i+1}] holding x; the partial interval [x, x_{i+1}] is integrated with
  // the same rule, so Mdot(x) is exact wherever the station sums are.
  const auto it = std::upper_bound(stations_.begin(), stations_.end(), x);
  if (it == stations_.end()) return point_flow_forward_of(x);
  const auto i1 = static_cast<std::size_t>(it - stations_.begin());
  // station_mass_flow_[i1] holds the sources forward of x_{i1}; add those in (x, x_{i1}].
  return station_mass_flow_[i1] + segment_integral(x, stations_[i1]) + point_flow_forward_of(x) -
         point_flow_forward_of(stations_[i1]);
}

double ChamberFlowProfile::integrate(
    const std::function<double(double x, double mass_flow)>& g) const {
  const numerics::GaussRule& rule = numerics::gauss_legendre(gauss_points_);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < stations_.size(); ++i)
    sum += numerics::integrate([&](double x) { return g(x, mass_flow(x)); }, stations_[i],
                             stations_[i + 1], rule);
  return sum;
}

double fluid_mass_per_length(double rho, double flow_area) {
  detail::require_non_negative("density", rho);
  detail::require_positive("flow_area", flow_area);
  return rho * flow_area;
}

double gas_speed(double mass_flow, double rho, double flow_area) {
  detail::require_non_negative("mass_flow", mass_flow);
  detail::require_non_negative("density", rho);
  detail::require_positive("flow_area", flow_area);
  if (mass_flow == 0.0) return 0.0;
  if (rho == 0.0) return std::numeric_limits<double>::infinity();
  return mass_flow / (rho * flow_area);
}

double mach_number(double speed, const GasProperties& gas) { return speed / sound_speed(gas); }

double pressure_ratio_from_mach(double mach, double gamma) {
  detail::require_non_negative("mach", mach);
  if (!(gamma > 1.0)) detail::fail("gamma", gamma, "ratio of specific heats must be > 1");
  return 1.0 / (1.0 + gamma * mach * mach);
}

double mach_from_pressure_ratio(double ratio, double gamma) {
  detail::require_finite("pressure_ratio", ratio);
  if (!(ratio > 0.0 && ratio <= 1.0)) detail::fail("pressure_ratio", ratio, "must lie in (0, 1]");
  if (!(gamma > 1.0)) detail::fail("gamma", gamma, "ratio of specific heats must be > 1");
  return std::sqrt((1.0 / ratio - 1.0) / gamma);
}

std::optional<double> pressure_ratio_from_mass_flow(double mass_flow, double flow_area,
                                                    double p_L, const GasProperties& gas) {
  detail::require_non_negative("mass_flow", mass_flow);
  detail::require_positive("flow_area", flow_area);
  detail::require_positive("chamber_pressure", p_L);
  const double g = gas.gamma;
  // (4.12): r = [1 + sqrt(1 + (g^2 - 1)(1 - K))] / (g + 1), K = 2 c_p T_L (Mdot / A_F)^2 / p_L^2;
  // the + root is the subsonic branch (r = 1 at Mdot = 0), the radicand vanishes at Mach 1.
  const double flux = mass_flow / flow_area;
  const double K = 2.0 * specific_heat_cp(gas) * gas.chamber_temperature * flux * flux / (p_L * p_L);
  const double radicand = 1.0 + (g * g - 1.0) * (1.0 - K);
  if (radicand < 0.0) return std::nullopt;
  return (1.0 + std::sqrt(radicand)) / (g + 1.0);
}

double choking_mass_flow(double flow_area, double p_L, const GasProperties& gas) {
  validate(gas);
  detail::require_positive("flow_area", flow_area);
  detail::require_non_negative("chamber_pressure", p_L);
  // Radicand of (4.12) zero: K* = g^2 / (g^2 - 1).
  const double g = gas.gamma;
  return flow_area * p_L * std::sqrt(g / (2.0 * (g + 1.0) * gas.R * gas.chamber_temperature));
}

double noninertial_pressure_change(double rho, double acceleration, double length) {
  detail::require_non_negative("density", rho);
  detail::require_finite("acceleration", acceleration);
  detail::require_positive("length", length);
  return rho * acceleration * length;
}

double friction_pressure_drop(const ChamberFlowProfile& profile, double rho, double flow_area,
                              double friction_factor, double hydraulic_diameter) {
  detail::require_positive("density", rho);
  detail::require_positive("flow_area", flow_area);
  detail::require_non_negative("friction_factor", friction_factor);
  detail::require_positive("hydraulic_diameter", hydraulic_diameter);
  // f rho v^2 z / (2 A_F) = 2 f rho v^2 / D_h with v = Mdot / (rho A_F).
  const double c = 2.0 * friction_factor / (rho * flow_area * flow_area * hydraulic_diameter);
  return c * profile.integrate([](double, double mdot) { return mdot * mdot; });
}

double circular_hydraulic_diameter(double flow_area) {
  detail::require_positive("flow_area", flow_area);
  return std::sqrt(4.0 * flow_area / std::numbers::pi);
}

FlowState flow_state(const ChamberFlowProfile& profile, double x, double p, double flow_area,
                     const GasProperties& gas) {
  FlowState s;
  s.x = x;
  s.p = p;
  s.flow_area = flow_area;
  s.rho = density(gas, p);
  s.m_F = fluid_mass_per_length(s.rho, flow_area);
  s.mass_flow = profile.mass_flow(x);
  s.speed = gas_speed(s.mass_flow, s.rho, flow_area);
  s.v_x = -s.speed;
  s.mach = mach_number(s.speed, gas);
  return s;
}

ChamberDiagnostics diagnose_chamber(const ChamberFlowProfile& profile, double p_L,
                                    double flow_area, const GasProperties& gas,
                                    double acceleration, const Friction& friction,
                                    const DiagnosticLimits& limits) {
  detail::require_positive("mach_limit", limits.mach_limit);
  detail::require_positive("pressure_drop_limit", limits.pressure_drop_limit);
  ChamberDiagnostics d;
  d.p_L = p_L;
  d.rho = density(gas, p_L);
  d.sound_speed = sound_speed(gas);
  d.nozzle_mass_flow = profile.nozzle_mass_flow();
  d.choking_mass_flow = choking_mass_flow(flow_area, p_L, gas);
  d.nozzle_speed = gas_speed(d.nozzle_mass_flow, d.rho, flow_area);
  d.nozzle_mach = mach_number(d.nozzle_speed, gas);
  d.noninertial_change = noninertial_pressure_change(d.rho, acceleration, profile.length());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (p_L > 0.0) {
    const std::optional<double> r =
        pressure_ratio_from_mass_flow(d.nozzle_mass_flow, flow_area, p_L, gas);
    d.nozzle_pressure_ratio = r ? *r : nan;
    d.nozzle_local_mach = r ? mach_from_pressure_ratio(*r, gas.gamma) : nan;
    d.flow_acceleration_drop = r ? p_L * (1.0 - *r) : nan;
    const double dh = friction.hydraulic_diameter > 0.0 ? friction.hydraulic_diameter
                                                        : circular_hydraulic_diameter(flow_area);
    d.friction_drop = friction_pressure_drop(profile, d.rho, flow_area, friction.factor, dh);
  } else if (d.nozzle_mass_flow > 0.0) {
    d.nozzle_pressure_ratio = d.nozzle_local_mach = d.flow_acceleration_drop = nan;
    d.friction_drop = nan;
    d.warnings.push_back(fmt::format(
        "chamber pressure is {} while the grain burns {} per unit time: no gas to carry it",
        p_L, d.nozzle_mass_flow));
  } else {
    d.nozzle_pressure_ratio = 1.0;  // no pressure, no flow: nothing to check
    return d;
  }
  const bool choked = std::isnan(d.nozzle_pressure_ratio);
  // The local Mach number of (4.12) is the consistent one; it exceeds the uniform-chamber
  // estimate v / sqrt(gamma R T), which reaches only 1 / sqrt(2 (gamma + 1)) at choking.
  d.mach_exceeds_limit = choked || d.nozzle_local_mach > limits.mach_limit;
  d.pressure_drop_exceeds_limit =
      choked || 1.0 - d.nozzle_pressure_ratio > limits.pressure_drop_limit;
  if (p_L > 0.0 && choked)
    d.warnings.push_back(fmt::format(
        "the chamber flow would choke: mass flow {} exceeds the sonic value {} of (4.12); the "
        "uniform-pressure model (paper Sec. 4.1) does not apply",
        d.nozzle_mass_flow, d.choking_mass_flow));
  if (!choked && d.mach_exceeds_limit)
    d.warnings.push_back(fmt::format(
        "chamber Mach number {:.3g} at the nozzle entrance exceeds {}, the limit of the "
        "uniform-pressure model (paper Sec. 4.1)",
        d.nozzle_local_mach, limits.mach_limit));
  if (!choked && d.pressure_drop_exceeds_limit)
    d.warnings.push_back(fmt::format(
        "flow-acceleration pressure drop {:.3g} % along the chamber exceeds {} % (4.12): the "
        "uniform chamber pressure is doubtful",
        100.0 * (1.0 - d.nozzle_pressure_ratio), 100.0 * limits.pressure_drop_limit));
  return d;
}

}  // namespace vmbeam::fluid
