// The parsed, validated input deck: what the body is, how it is loaded and how to solve.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "apps/deck_flow.h"
#include "apps/options.h"
#include "dynamics/rocket_transient.h"
#include "fem/end_burner_grain.h"
#include "fem/grain.h"
#include "fem/port_grain.h"
#include "fluid/port_burn.h"

namespace vmbeam::app {

/// model.end_loads: whether the closure and nozzle forces turn with the deflected ends
/// (docs/flow_terms.md Sec. 5).
enum class EndLoads {
  axis_fixed,  ///< along the body's x axis (the paper's)
  follower,    ///< along the end tangents: the load stiffness K_F at the end nodes
};

template <>
struct OptionNames<EndLoads> {
  static constexpr std::array<std::pair<EndLoads, std::string_view>, 2> table{
      {{EndLoads::axis_fixed, "axis-fixed"}, {EndLoads::follower, "follower"}}};
};

/// grain.kind: how the propellant of a segment is laid out and burns (README "The grain").
enum class GrainKind {
  uniform,     ///< uniform along the segment, burning at a constant rate (paper 5.15)
  table,       ///< m_prop(x, t) tabulated, bilinear in between
  tapered,     ///< linear in x, burning out together or point by point
  end_burner,  ///< uniform, burning from one face with a moving front
  port,        ///< a cylindrical port burning radially, r_dot = a p^n (docs/grains.md Sec. 4)
};

template <>
struct OptionNames<GrainKind> {
  static constexpr std::array<std::pair<GrainKind, std::string_view>, 5> table{
      {{GrainKind::uniform, "uniform"},
       {GrainKind::table, "table"},
       {GrainKind::tapered, "tapered"},
       {GrainKind::end_burner, "end-burner"},
       {GrainKind::port, "port"}}};
};
template <>
struct OptionNames<fluid::BurnEnds> {
  static constexpr std::array<std::pair<fluid::BurnEnds, std::string_view>, 4> table{
      {{fluid::BurnEnds::none, "none"},
       {fluid::BurnEnds::aft, "aft"},
       {fluid::BurnEnds::forward, "forward"},
       {fluid::BurnEnds::both, "both"}}};
};
template <>
struct OptionNames<fem::BurnFace> {
  static constexpr std::array<std::pair<fem::BurnFace, std::string_view>, 2> table{
      {{fem::BurnFace::aft, "aft"}, {fem::BurnFace::forward, "forward"}}};
};

template <>
struct OptionNames<dyn::FlightModel> {
  static constexpr std::array<std::pair<dyn::FlightModel, std::string_view>, 2> table{
      {{dyn::FlightModel::straight, "straight"}, {dyn::FlightModel::planar, "planar"}}};
};

/// Propellant of one segment. Every kind gives the initial mass per length (its mean and its
/// smallest value over the segment); the uniform kind also its burn rate, the others their
/// grain model.
struct GrainSpec {
  GrainKind kind = GrainKind::uniform;
  std::string key = "grain";     ///< the deck table: "grain" or "segment.N.grain"
  double propellant_mass = 0.0;  ///< per unit length at ignition (other kinds: the mean over the segment)
  double propellant_mass_min = 0.0;  ///< the smallest propellant per length over the segment at t = 0
  double burn_rate = 0.0;        ///< uniform: mass per unit length per unit time (0 for the other kinds)
  bool from_m0 = false;          ///< given as m0 (the paper's form) rather than propellant_mass
  // table: grain.x, grain.t, grain.mass (one row per time)
  std::vector<double> x, t;
  std::vector<std::vector<double>> mass;
  // tapered: grain.propellant_mass_aft, _fwd and the burnout time of each end
  double mass_aft = 0.0, mass_fwd = 0.0, burnout_aft = 0.0, burnout_fwd = 0.0;
  // end-burner: grain.burn_from and the front speed (grain.front_speed, or length / burnout_time)
  fem::BurnFace burn_from = fem::BurnFace::aft;
  double front_speed = 0.0;
  // port: the case radius, the initial port, the propellant density, the burn law
  // r_dot = a p^n, which end faces burn and the station count of the burn's integration
  double outer_radius = 0.0, port_radius = 0.0, density = 0.0;
  double rate_coefficient = 0.0, pressure_exponent = 0.0;
  fluid::BurnEnds burn_ends = fluid::BurnEnds::none;
  int stations = 32;
  /// The port grain's model (also in `model`), for its radius and the bore's state.
  std::shared_ptr<const fem::PortGrain> port;
  /// The port grain's burn (the bore's pressures and mass flow at any radii).
  std::shared_ptr<const fluid::PortBurn> burn;
  /// The grain of every kind but uniform, built and validated with the segment's position
  /// when the deck is read (the uniform grain is built with the flow, which may drive it).
  std::shared_ptr<const fem::Grain> model;

  bool uniform() const { return kind == GrainKind::uniform; }
  /// The key under `key` that gives the initial mass per length ("m0", "propellant_mass",
  /// "mass", "propellant_mass_aft" or "_fwd": the smaller), for messages.
  std::string mass_key() const;
  /// When the grain is exhausted (infinity if it does not burn).
  double burnout_time() const;
};

struct SegmentSpec {
  double length = 0.0;
  double E = 0.0;
  double area = 0.0;
  double I = 0.0;
  double case_mass = 0.0;
  int elements = 0;
  double grading = 1.0;
  double x_aft = 0.0;  ///< body coordinate of the segment's aft end
  double x_fwd = 0.0;  ///< and of its forward end
  GrainSpec grain;
  bool own_grain = false;  ///< [[segment]] form: the segment has its own grain table
};

struct PointMassSpec {
  double mass = 0.0;
  double inertia = 0.0;
  double x = 0.0;
};

struct MeshSpec {
  int quadrature_points = 5;
  fem::MassScheme mass = fem::MassScheme::consistent;
};

struct FlightSpec {
  double gravity = 0.0;      ///< g in the deck's units (0: no gravity)
  double theta0_deg = 90.0;  ///< flight-path angle, 90 = vertical
  double theta_rate0 = 0.0;        ///< planar: initial attitude rate theta'(0), rad per unit time
  double lateral_velocity0 = 0.0;  ///< planar: initial velocity across the initial path
};

struct ModelSpec {
  AxialForceModel axial_force = AxialForceModel::dynamic;
  PressureTension pressure_tension = PressureTension::wall;
  bool mass_rate_term = false;
  dyn::FlightModel flight = dyn::FlightModel::straight;  ///< model.flight (docs/planar.md)
  EndLoads end_loads = EndLoads::axis_fixed;  ///< model.end_loads
  bool gas_coriolis = false;                  ///< model.gas_coriolis (the Coriolis term alone)
};

struct ModesSpec {
  int count = 6;
  double time = 0.0;
};

struct SolverSpec {
  dyn::Method method = dyn::Method::newmark;
  double dt = 0.0;                 ///< 0: automatic (explicit: safety x the stability limit)
  std::vector<double> dt_times, dt_values;  ///< solver.dt_schedule: steps from each time on
  double t_end = 0.0;
  double beta = 0.25;
  double gamma = 0.5;
  double alpha = -0.05;   ///< HHT alpha in [-1/3, 0]
  double rho_inf = 0.8;   ///< generalized-alpha spectral radius at infinity
  double safety = 0.9;    ///< central difference: dt = safety * stability limit
  long long max_steps = 100'000'000;  ///< a run that needs more steps is refused
};

struct OutputSpec {
  int every = 1;
  std::vector<double> shape_times;
  bool vtk = false;    ///< write the ParaView series fields.pvd
  int vtk_every = 0;   ///< a .vtu every k-th output as well as at the shape times (0: shapes only)
  OutputFrame frame = OutputFrame::mean_axes;
};

struct InitialSpec {
  int lateral_mode = 0;  ///< 0: none; k: the k-th free-free bending mode
  double lateral_amplitude = 0.0;
};

struct SeriesSpec {
  int terms = 20;
  int lateral_terms = 2;
  series::AxialForm form = series::AxialForm::exact;
};

/// The whole deck. Units are the user's, consistent (the paper deck: lb, in, s).
struct Deck {
  std::string path;
  bool short_form = false;  ///< the body is given as [body] (one segment), not [[segment]]
  std::vector<SegmentSpec> segments;
  std::vector<PointMassSpec> point_masses;
  MeshSpec mesh;
  FlowDeck flow;
  FlowContext flow_context;
  FlightSpec flight;
  ModelSpec model;
  ModesSpec modes;
  SolverSpec solver;
  OutputSpec output;
  InitialSpec initial;
  SeriesSpec series;
  double length() const;
  /// The key of segment k's element count: mesh.elements in the [body] form, else
  /// segment.k.elements.
  std::string elements_key(std::size_t k) const;
  /// Throws InputError when the mass per length of a segment would vanish at or before
  /// time t (burnout of a grain whose segment has no case mass, or the first point of a
  /// non-uniform grain to burn out: fem::Grain::depletion_time); `key` names the time.
  void check_mass_positive_until(double t, const std::string& key) const;
};

/// The integrator parameters of [solver].
dyn::IntegratorParameters integrator_parameters(const SolverSpec& solver);

/// Reads and validates a deck file with `--set` overrides applied first. Throws
/// InputError naming the key and value for any bad input (see README for every key).
Deck load_deck(const std::string& path, const std::vector<std::string>& overrides);
/// The same from TOML text (tests).
Deck parse_deck(toml::table root, const std::vector<std::string>& overrides,
                const std::string& path = "<text>");

}  // namespace vmbeam::app
