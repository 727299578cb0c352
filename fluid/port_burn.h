// The radial burn of a cylindrical-port grain: port radius r(x, t) along the bore with the
// local pressure of the bore flow, under a given or an equilibrium chamber pressure.
#pragma once

#include <memory>
#include <vector>

#include "fluid/gas.h"
#include "fluid/pressure_history.h"

namespace vmbeam::fluid {

/// Which end faces of the grain burn besides the port (an uninhibited face regresses
/// axially at the burn rate of the pressure there).
enum class BurnEnds { none, aft, forward, both };

/// The grain and its burn law r_dot = a p^n (docs/grains.md Sec. 4, eq. G4.1).
struct PortGrainGeometry {
  double x_aft = 0.0;              ///< body coordinate of the grain's aft (nozzle) end
  double x_fwd = 0.0;              ///< and of its forward (head) end, > x_aft
  double outer_radius = 0.0;       ///< R, the case's inner radius (the web ends there)
  double port_radius = 0.0;        ///< r_p, the initial port radius, 0 < r_p < R
  double density = 0.0;            ///< rho_p, propellant mass per volume, > 0
  double rate_coefficient = 0.0;   ///< a, length / (time pressure^n), > 0
  double pressure_exponent = 0.0;  ///< n, in [0, 1) (n >= 1 has no stable equilibrium)
  BurnEnds ends = BurnEnds::none;
};

/// Numerical choices of the burn integration.
struct PortBurnOptions {
  int stations = 32;           ///< intervals of the uniform station grid along the grain, >= 1
  /// The stations themselves instead (strictly increasing from x_aft to x_fwd, e.g. element
  /// nodes, so that no element holds a station inside); empty: the uniform grid.
  std::vector<double> station_points;
  int steps_per_burn = 2000;   ///< RK4 steps over the web time estimated at t = 0
  bool bore_pressure_drop = true;  ///< false: the local pressure is the chamber pressure
};

/// The bore at one instant: pressures, mass flow and burn rates at the stations.
struct PortBoreState {
  double chamber_pressure = 0.0;    ///< p_c, the head-end (stagnation) pressure
  std::vector<double> pressure;     ///< p(x_j), the local static pressure (G4.6)
  std::vector<double> mass_flow;    ///< Mdot(x_j), what burns forward of x_j (G4.4)
  std::vector<double> radius_rate;  ///< a p(x_j)^n (G4.1)
  double face_rate_aft = 0.0;       ///< dx/dt of the aft face (>= 0), 0 when it does not burn
  double face_rate_fwd = 0.0;       ///< dx/dt of the forward face (<= 0)
  double nozzle_mass_flow = 0.0;    ///< Mdot at the grain's aft end: all the gas made
  double nozzle_mach = 0.0;         ///< local Mach number there (G4.6)
  double nozzle_stagnation_pressure = 0.0;  ///< p_0 there, what feeds the throat (G4.8)
  double burning_area = 0.0;        ///< A_b, the burning surface (port and faces)
};

/// The integrated burn: station radii and face positions on a uniform time grid, each with
/// its time rate, and the chamber pressure at each time. Radii are the unclamped
/// continuation of the burn law past the case wall (the web is gone where r >= R), so that
/// every row is a smooth function of time and the wall is met exactly by min(r, R).
struct PortBurnHistory {
  std::vector<double> stations;     ///< x_0 = x_aft < ... < x_N = x_fwd
  double dt = 0.0;                  ///< spacing of the time rows
  std::vector<double> times;        ///< t_i = i dt
  std::vector<double> radius;       ///< row-major, times.size() rows of stations.size()
  std::vector<double> radius_rate;  ///< the same layout
  std::vector<double> face_aft, face_aft_rate, face_fwd, face_fwd_rate;  ///< per row
  std::vector<double> chamber_pressure;  ///< p_c per row
  std::vector<double> nozzle_mass_flow;  ///< the gas made, per row
  bool burned_out = false;          ///< the last row has no propellant left
};

/// The ideal characteristic velocity c* = sqrt(R T / gamma) ((gamma + 1) / 2)^((gamma + 1) /
/// (2 (gamma - 1))) of the chamber gas (Sutton & Biblarz, Rocket Propulsion Elements, 2017,
/// eq. 3-32); G4.8.
double ideal_characteristic_velocity(const GasProperties& gas);

/// The equilibrium chamber pressure p = (a rho_p A_b c* / A_T)^(1 / (1 - n)) of a uniform
/// chamber (G4.9; Sutton & Biblarz eq. 12-6).
double equilibrium_pressure(double rate_coefficient, double pressure_exponent, double density,
                            double burning_area, double characteristic_velocity, double throat_area);

/// The burn of one port grain. Parameters are validated at construction (throws
/// numerics::ParameterError naming "outer_radius", "port_radius", "density",
/// "rate_coefficient", "pressure_exponent", "stations", "steps_per_burn",
/// "characteristic_velocity" or "throat_area").
class PortBurn {
 public:
  /// `pressure` is the given chamber-pressure history; null means the equilibrium of the
  /// throat's mass balance (G4.8).
  PortBurn(const PortGrainGeometry& grain, const GasProperties& gas, double throat_area,
           double characteristic_velocity, std::shared_ptr<const PressureHistory> pressure,
           const PortBurnOptions& options = {});

  /// The station coordinates.
  const std::vector<double>& stations() const { return stations_; }
  /// The bore at time t for unclamped station radii r (one per station) and face positions.
  /// `guess` starts the equilibrium iteration (0: from the uniform-chamber closed form).
  PortBoreState bore(double t, const std::vector<double>& r, double face_aft, double face_fwd,
                     double guess = 0.0) const;
  /// Integrates the burn from the initial port to burnout (RK4, G4.10). Throws
  /// numerics::ParameterError naming "port_radius" when the bore flow would choke, or
  /// "chamber_pressure" when the given pressure does not burn the grain out.
  PortBurnHistory integrate() const;
  /// The propellant left for radii r and faces (exact for r linear between stations).
  double propellant_mass(const std::vector<double>& r, double face_aft, double face_fwd) const;

  const PortGrainGeometry& grain() const { return g_; }

 private:
  PortGrainGeometry g_;
  GasProperties gas_;
  double A_T_, c_star_;
  std::shared_ptr<const PressureHistory> pressure_;
  PortBurnOptions opt_;
  std::vector<double> stations_;
};

}  // namespace vmbeam::fluid
