// Gas flow along the chamber: Mdot(x), gas velocity, Mach number, pressure-change estimates.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fluid/gas.h"

namespace vmbeam::fluid {

/// Mass flow through the chamber sections, Mdot(x) = integral_x^{L/2} burn_rate (4.1), for
/// a grain whose burn rate per unit length (mass per length per time, >= 0, at one frozen
/// time) is any callable. The stations x_0 < ... < x_n span the chamber: x_0 = -L/2 is the
/// nozzle entrance, x_n = +L/2 the closed forward end, so Mdot(x_n) = 0 and Mdot(x_0) is
/// the whole motor's flow. Each station interval is integrated by Gauss-Legendre
/// quadrature (exact for the uniform burn with any rule; n points are exact for a burn rate
/// that is a polynomial of degree 2n - 1 on each interval).
class ChamberFlowProfile {
 public:
  /// stations strictly increasing, at least two; gauss_points in 1..64 (numerics::gauss_legendre).
  /// point_sources: gas made at single sections (a burning end face), each (x, mass per
  /// time >= 0); it flows past every section aft of x.
  ChamberFlowProfile(std::function<double(double)> burn_rate, std::vector<double> stations,
                     int gauss_points = 3, std::vector<std::pair<double, double>> point_sources = {});
  /// Mdot(x) for x in [x_0, x_n] (4.1); throws numerics::ParameterError outside.
  double mass_flow(double x) const;
  /// Mdot at the nozzle entrance x_0: the whole motor's mass flow.
  double nozzle_mass_flow() const { return station_mass_flow_.front(); }
  /// The stations, aft (nozzle) to forward.
  const std::vector<double>& stations() const { return stations_; }
  /// Mdot at each station.
  const std::vector<double>& station_mass_flow() const { return station_mass_flow_; }
  /// Chamber length L = x_n - x_0.
  double length() const { return stations_.back() - stations_.front(); }
  /// Integral over the chamber of g(x, Mdot(x)) by the profile's Gauss rule on each station
  /// interval (used for the friction estimate (4.14)).
  double integrate(const std::function<double(double x, double mass_flow)>& g) const;

 private:
  double burn_rate_at(double x) const;
  double segment_integral(double a, double b) const;

  std::function<double(double)> burn_rate_;
  std::vector<double> stations_;
  std::vector<double> station_mass_flow_;
  int gauss_points_;
  std::vector<std::pair<double, double>> point_sources_;
  // The point sources forward of x (strictly).
  double point_flow_forward_of(double x) const;
};

/// Fluid mass per unit length m_F = rho A_F (paper Sec. 4.1).
double fluid_mass_per_length(double rho, double flow_area);

/// Gas speed relative to the case v = Mdot / (rho A_F) (4.4), directed toward the nozzle
/// (-x); 0 when Mdot = 0, +infinity when Mdot > 0 and rho = 0 (inconsistent input).
double gas_speed(double mass_flow, double rho, double flow_area);

/// Mach number v / sqrt(gamma R T) at the chamber temperature (the paper's uniform-T
/// chamber); the local static temperature is lower by 1 + (gamma - 1) M^2 / 2, so the local
/// Mach number is higher (mach_from_pressure_ratio gives it).
double mach_number(double speed, const GasProperties& gas);

/// p / p_L = 1 / (1 + gamma M^2) of constant-area flow fed by mass added with no axial
/// momentum from a closed end at rest (4.3 integrated, no body force); M is the local Mach
/// number. Equivalent to (4.12) (docs/fluid.md).
double pressure_ratio_from_mach(double mach, double gamma);

/// Local Mach number from the pressure ratio r = p / p_L, inverting 1 / (1 + gamma M^2).
double mach_from_pressure_ratio(double ratio, double gamma);

/// p / p_L from (4.12) (subsonic root) for mass flow Mdot through area A_F below a closed
/// end at pressure p_L and temperature T_L = chamber_temperature; empty when Mdot exceeds
/// the sonic (choking) value, where the uniform-chamber flow has no solution.
std::optional<double> pressure_ratio_from_mass_flow(double mass_flow, double flow_area,
                                                    double p_L, const GasProperties& gas);

/// Mass flow Mdot* at which the mass-addition flow of (4.12) reaches Mach 1 (Price's
/// normalisation, Sec. 4.1): A_F p_L sqrt(gamma / (2 (gamma + 1) R T_L)).
double choking_mass_flow(double flow_area, double p_L, const GasProperties& gas);

/// Pressure rise toward the nozzle from the chamber's acceleration, rho a length (4.13).
double noninertial_pressure_change(double rho, double acceleration, double length);

/// Friction pressure drop along the chamber, integral of f rho v^2 z / (2 A_F) dx (4.14)
/// with z / A_F = 4 / hydraulic_diameter, v from the profile's Mdot(x).
double friction_pressure_drop(const ChamberFlowProfile& profile, double rho, double flow_area,
                              double friction_factor, double hydraulic_diameter);

/// Diameter of the circle of area A_F, the hydraulic diameter 4 A_F / z of a round bore.
double circular_hydraulic_diameter(double flow_area);

/// The gas at one section: what the distributed fluid loads need.
struct FlowState {
  double x = 0.0;            ///< body coordinate of the section
  double p = 0.0;            ///< chamber pressure (uniform, Sec. 4.1)
  double flow_area = 0.0;    ///< A_F
  double rho = 0.0;          ///< density (4.5)
  double m_F = 0.0;          ///< fluid mass per length rho A_F
  double mass_flow = 0.0;    ///< Mdot(x) (4.1), toward the nozzle
  double speed = 0.0;        ///< |v| = Mdot / (rho A_F) (4.4)
  double v_x = 0.0;          ///< signed axial gas velocity, -speed (flow runs to -x)
  double mach = 0.0;         ///< speed / sqrt(gamma R T)
  /// m_F v_x = -Mdot (rho A_F times Mdot / (rho A_F)), finite even where rho = 0.
  double momentum_per_length() const { return -mass_flow; }
};

/// The gas state at section x for chamber pressure p and flow area A_F.
FlowState flow_state(const ChamberFlowProfile& profile, double x, double p, double flow_area,
                     const GasProperties& gas);

/// Friction model for (4.14): Fanning friction factor (Wimpress p. 33: 0.005) and the
/// hydraulic diameter 4 A_F / z (0 selects the round bore of area A_F).
struct Friction {
  double factor = 0.005;
  double hydraulic_diameter = 0.0;
};

/// Limits of the uniform-pressure chamber model (paper Sec. 4.1).
struct DiagnosticLimits {
  double mach_limit = 0.4;            ///< the paper's stated limit of validity
  double pressure_drop_limit = 0.05;  ///< 1 - p_N / p_L tolerated (Price, via the paper)
};

/// Order-of-magnitude checks of the uniform-pressure assumption at one time (Sec. 4.1).
struct ChamberDiagnostics {
  double p_L = 0.0;                    ///< chamber (forward-end) pressure
  double rho = 0.0;                    ///< density (4.5)
  double sound_speed = 0.0;            ///< sqrt(gamma R T)
  double nozzle_mass_flow = 0.0;       ///< Mdot(-L/2)
  double choking_mass_flow = 0.0;      ///< Mdot* of (4.12)
  double nozzle_speed = 0.0;           ///< v(-L/2) (4.4)
  double nozzle_mach = 0.0;            ///< v(-L/2) / sqrt(gamma R T), chamber rho and T
  double nozzle_local_mach = 0.0;      ///< Mach number at -L/2 from (4.12); NaN if choked
  double nozzle_pressure_ratio = 0.0;  ///< p_N / p_L from (4.12); NaN if choked
  double flow_acceleration_drop = 0.0; ///< p_L - p_N from (4.12); NaN if choked
  double noninertial_change = 0.0;     ///< rho a L (4.13), a rise toward the nozzle
  double friction_drop = 0.0;          ///< (4.14)
  bool mach_exceeds_limit = false;     ///< nozzle_local_mach > mach_limit, or choked
  bool pressure_drop_exceeds_limit = false;  ///< 1 - p_N / p_L > pressure_drop_limit or choked
  std::vector<std::string> warnings;   ///< one sentence per exceeded limit; empty if none
};

/// Evaluates the chamber checks for pressure p_L, area A_F and axial acceleration a.
ChamberDiagnostics diagnose_chamber(const ChamberFlowProfile& profile, double p_L,
                                    double flow_area, const GasProperties& gas,
                                    double acceleration, const Friction& friction = {},
                                    const DiagnosticLimits& limits = {});

}  // namespace vmbeam::fluid
