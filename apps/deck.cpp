#include "apps/deck.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "apps/deck_flow.h"
#include "apps/deck_limits.h"
#include "apps/deck_reader.h"
#include "apps/input_error.h"
#include "fem/mesh.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "numerics/number_text.h"

namespace vmbeam::app {

namespace {

// An option key parsed into its enum (apps/options.h holds the names).
template <class E>
E choice(DeckReader& r, const std::string& key, E fallback) {
  const auto text = r.string(key);
  if (!text) return fallback;
  E value = fallback;
  if (!parse_option(*text, value)) {
    throw InputError(key, "\"" + *text + "\"", "must be one of " + option_list<E>());
  }
  return value;
}

int count_at_least(DeckReader& r, const std::string& key, long long fallback, long long min) {
  const long long v = r.integer(key).value_or(fallback);
  if (v < min) throw InputError(key, std::to_string(v), "must be at least " + std::to_string(min));
  if (v > std::numeric_limits<int>::max()) throw InputError(key, std::to_string(v), "too large");
  return static_cast<int>(v);
}

// The uniform grain: m0 (total initial mass per length, case included, as the paper's 5.15)
// with burn_rate, or propellant_mass with burnout_time (or burn_rate).
void read_uniform_grain(DeckReader& r, const std::string& prefix, double case_mass, const std::string& case_key,
                        GrainSpec& g) {
  const bool has_m0 = r.has(prefix + ".m0");
  const bool has_prop = r.has(prefix + ".propellant_mass");
  if (has_m0 && has_prop) {
    throw InputError(prefix + ".propellant_mass", "", "give either " + prefix + ".m0 or " +
                                                          prefix + ".propellant_mass, not both");
  }
  if (!has_m0 && !has_prop) {
    r.number(prefix + ".burn_rate");
    r.number(prefix + ".burnout_time");
    if (r.has(prefix + ".burn_rate") || r.has(prefix + ".burnout_time"))
      throw InputError(prefix + ".m0", "", "missing: a burn needs " + prefix + ".m0 or " + prefix + ".propellant_mass");
    return;  // an inert segment
  }
  if (has_m0) {
    const double m0 = positive(prefix + ".m0", r.require_number(prefix + ".m0"));
    if (m0 < case_mass) {
      throw InputError(prefix + ".m0", format_value(m0),
                       "less than " + case_key + " = " + format_value(case_mass) +
                           " (m0 is the total initial mass per length, case included)");
    }
    g.propellant_mass = m0 - case_mass;
    g.from_m0 = true;
  } else {
    g.propellant_mass = non_negative(prefix + ".propellant_mass", r.require_number(prefix + ".propellant_mass"));
  }
  const auto rate = r.number(prefix + ".burn_rate");
  const auto tb = r.number(prefix + ".burnout_time");
  if (rate && tb) {
    throw InputError(prefix + ".burnout_time", format_value(*tb),
                     "give either " + prefix + ".burn_rate or " + prefix + ".burnout_time, not both");
  }
  if (rate) g.burn_rate = non_negative(prefix + ".burn_rate", *rate);
  if (tb) g.burn_rate = g.propellant_mass / positive(prefix + ".burnout_time", *tb);
  g.propellant_mass_min = g.propellant_mass;
}

// The table kind's rows: grain.mass is an array of arrays of numbers, named "mass[i][j]".
std::vector<std::vector<double>> read_rows(DeckReader& r, const std::string& key) {
  r.touch(key);
  if (!r.has(key)) throw InputError(key, "", "missing; one array of masses per length per time is required");
  if (r.value_text(key) != "an array") throw InputError(key, r.value_text(key), "must be an array of rows (arrays of numbers)");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; r.has(key + "." + std::to_string(i)); ++i) {
    const std::string dotted = key + "." + std::to_string(i);
    const std::string named = key + numerics::index_text(i);
    try {
      rows.push_back(*r.numbers(dotted));
    } catch (const InputError& e) {
      // DeckReader names an array element by its dotted path; the deck writes mass[i][j].
      std::string k = e.key();
      if (k.rfind(dotted, 0) == 0) k = named + k.substr(dotted.size());
      throw InputError(k, e.value(), e.reason() == "must be an array of numbers" ? "must be a row of numbers, one mass per length per entry of " + key.substr(0, key.size() - 4) + "x" : e.reason());
    }
  }
  return rows;
}

// The tapered kind: propellant_mass_aft and _fwd with burnout_time, or with
// burnout_time_aft and burnout_time_fwd.
void read_tapered_grain(DeckReader& r, const std::string& prefix, GrainSpec& g) {
  g.mass_aft = non_negative(prefix + ".propellant_mass_aft", r.require_number(prefix + ".propellant_mass_aft"));
  g.mass_fwd = non_negative(prefix + ".propellant_mass_fwd", r.require_number(prefix + ".propellant_mass_fwd"));
  const auto tb = r.number(prefix + ".burnout_time");
  const auto ta = r.number(prefix + ".burnout_time_aft");
  const auto tf = r.number(prefix + ".burnout_time_fwd");
  if (tb && (ta || tf)) {
    throw InputError(prefix + ".burnout_time", format_value(*tb),
                     "give either " + prefix + ".burnout_time or " + prefix + ".burnout_time_aft and " + prefix +
                         ".burnout_time_fwd, not both");
  }
  if (tb) {
    g.burnout_aft = g.burnout_fwd = positive(prefix + ".burnout_time", *tb);
  } else if (ta && tf) {
    g.burnout_aft = positive(prefix + ".burnout_time_aft", *ta);
    g.burnout_fwd = positive(prefix + ".burnout_time_fwd", *tf);
  } else {
    const std::string missing = ta ? prefix + ".burnout_time_fwd" : tf ? prefix + ".burnout_time_aft" : prefix + ".burnout_time";
    throw InputError(missing, "", "missing: a tapered grain needs " + prefix + ".burnout_time or both " + prefix +
                                      ".burnout_time_aft and " + prefix + ".burnout_time_fwd");
  }
}

// The end-burner kind: propellant_mass, burn_from and front_speed or burnout_time.
void read_end_burner_grain(DeckReader& r, const std::string& prefix, double case_mass, const std::string& case_key,
                           double length, GrainSpec& g) {
  g.propellant_mass = positive(prefix + ".propellant_mass", r.require_number(prefix + ".propellant_mass"));
  g.burn_from = choice(r, prefix + ".burn_from", fem::BurnFace::aft);
  const auto v = r.number(prefix + ".front_speed");
  const auto tb = r.number(prefix + ".burnout_time");
  if (v && tb) {
    throw InputError(prefix + ".burnout_time", format_value(*tb),
                     "give either " + prefix + ".front_speed or " + prefix + ".burnout_time, not both");
  }
  if (!v && !tb) {
    throw InputError(prefix + ".front_speed", "", "missing: an end-burner needs " + prefix + ".front_speed or " +
                                                     prefix + ".burnout_time");
  }
  g.front_speed = v ? positive(prefix + ".front_speed", *v) : length / positive(prefix + ".burnout_time", *tb);
  if (!(case_mass > 0.0)) {
    throw InputError(case_key, format_value(case_mass),
                     "an end-burner (" + prefix + ".kind) needs a case mass: behind its front the propellant is "
                     "gone, and the segment would have no mass there");
  }
}

// The port kind: outer_radius, port_radius, density, the burn law r_dot = a p^n
// (rate_coefficient, pressure_exponent), burn_ends and stations (docs/grains.md Sec. 4).
void read_port_grain(DeckReader& r, const std::string& prefix, double case_mass, const std::string& case_key,
                     GrainSpec& g) {
  g.outer_radius = positive(prefix + ".outer_radius", r.require_number(prefix + ".outer_radius"));
  g.port_radius = positive(prefix + ".port_radius", r.require_number(prefix + ".port_radius"));
  if (!(g.port_radius < g.outer_radius)) {
    throw InputError(prefix + ".port_radius", format_value(g.port_radius),
                     "must be less than " + prefix + ".outer_radius = " + format_value(g.outer_radius) +
                         " (the port lies inside the case; no web would be left to burn)");
  }
  g.density = positive(prefix + ".density", r.require_number(prefix + ".density"));
  g.rate_coefficient = positive(prefix + ".rate_coefficient", r.require_number(prefix + ".rate_coefficient"));
  g.pressure_exponent = non_negative(prefix + ".pressure_exponent", r.require_number(prefix + ".pressure_exponent"));
  if (!(g.pressure_exponent < 1.0)) {
    throw InputError(prefix + ".pressure_exponent", format_value(g.pressure_exponent),
                     "must be < 1: with n >= 1 the chamber pressure has no stable equilibrium with the throat "
                     "(a rise in pressure makes more gas than the throat passes)");
  }
  g.burn_ends = choice(r, prefix + ".burn_ends", fluid::BurnEnds::none);
  g.stations = count_at_least(r, prefix + ".stations", 32, 1);
  if (g.stations > 10000) throw InputError(prefix + ".stations", std::to_string(g.stations), "must be at most 10000");
  // Uniform at ignition: rho_p pi (R^2 - r_p^2) per length (G4.3).
  g.propellant_mass = g.density * std::numbers::pi * (g.outer_radius * g.outer_radius - g.port_radius * g.port_radius);
  g.propellant_mass_min = g.propellant_mass;
  if (g.burn_ends != fluid::BurnEnds::none && !(case_mass > 0.0)) {
    throw InputError(case_key, format_value(case_mass),
                     "a port grain with burning ends (" + prefix + ".burn_ends) needs a case mass: behind a burning "
                     "face the propellant is gone, and the segment would have no mass there");
  }
}

// The grain of a segment: prefix is "grain" or "segment.N.grain"; grain.kind selects the
// model, "uniform" by default (the keys of the other kinds are in README, "The grain").
GrainSpec read_grain(DeckReader& r, const std::string& prefix, double case_mass, const std::string& case_key,
                     double length) {
  GrainSpec g;
  g.key = prefix;
  g.kind = choice(r, prefix + ".kind", GrainKind::uniform);
  switch (g.kind) {
    case GrainKind::uniform: read_uniform_grain(r, prefix, case_mass, case_key, g); break;
    case GrainKind::table:
      g.x = r.numbers(prefix + ".x").value_or(std::vector<double>{});
      if (!r.has(prefix + ".x")) throw InputError(prefix + ".x", "", "missing; the table's body coordinates are required");
      g.t = r.numbers(prefix + ".t").value_or(std::vector<double>{});
      if (!r.has(prefix + ".t")) throw InputError(prefix + ".t", "", "missing; the table's times are required");
      g.mass = read_rows(r, prefix + ".mass");
      break;
    case GrainKind::tapered: read_tapered_grain(r, prefix, g); break;
    case GrainKind::end_burner: read_end_burner_grain(r, prefix, case_mass, case_key, length, g); break;
    case GrainKind::port: read_port_grain(r, prefix, case_mass, case_key, g); break;
  }
  return g;
}

// The grain model of a non-uniform kind on its segment, validated by the fem library (its
// parameter names are the deck's keys under the grain's table), and the initial mass per
// length it gives: the mean and the smallest value over the segment.
void build_grain_model(SegmentSpec& s) {
  GrainSpec& g = s.grain;
  if (g.uniform() || g.kind == GrainKind::port) return;  // the port grain is built with the flow
  with_deck_keys({}, g.key, [&] {
    switch (g.kind) {
      case GrainKind::uniform: break;
      case GrainKind::port: break;
      case GrainKind::table: g.model = std::make_shared<fem::TableGrain>(g.x, g.t, g.mass, s.x_aft, s.x_fwd); break;
      case GrainKind::tapered:
        g.model = std::make_shared<fem::TaperedGrain>(s.x_aft, s.x_fwd, g.mass_aft, g.mass_fwd, g.burnout_aft, g.burnout_fwd);
        break;
      case GrainKind::end_burner:
        g.model = std::make_shared<fem::EndBurnerGrain>(s.x_aft, s.x_fwd, g.propellant_mass, g.burn_from, g.front_speed);
        break;
    }
  });
  g.propellant_mass = fem::propellant_mass(*g.model, s.x_aft, s.x_fwd, 0.0) / s.length;
  g.propellant_mass_min = fem::propellant_mass_min(*g.model, s.x_aft, s.x_fwd, 0.0);
}

// The port grain of the deck, if any: at most one, and the only grain that burns (its bore
// is the flow passage of the whole motor).
SegmentSpec* port_segment(Deck& d) {
  SegmentSpec* port = nullptr;
  for (SegmentSpec& s : d.segments) {
    if (s.grain.kind != GrainKind::port) continue;
    if (port) {
      throw InputError(s.grain.key + ".kind", "\"port\"",
                       "a deck takes one port grain (" + port->grain.key + " is one; in the [[segment]] form a "
                       "shared [grain] applies to every segment, so give the port grain to one segment)");
    }
    port = &s;
  }
  if (!port) return nullptr;
  for (const SegmentSpec& s : d.segments) {
    if (&s == port || s.grain.propellant_mass == 0.0) continue;
    throw InputError(s.grain.key + ".kind", "\"" + std::string(option_name(s.grain.kind)) + "\"",
                     "beside the port grain [" + port->grain.key + "] no other grain may burn: the port's bore "
                     "carries the motor's whole flow (leave that segment inert)");
  }
  return port;
}

// Integrates the port grain's burn (fluid::PortBurn, docs/grains.md Sec. 4) and hands the
// transient its grain m_prop(x, t), the flow areas at the nozzle entrance and at the forward
// closure and, with flow.chamber_pressure = "equilibrium", the chamber pressure history.
void build_port_grain(Deck& d, SegmentSpec& s) {
  GrainSpec& g = s.grain;
  fluid::FlowModel& m = d.flow.model;
  const fluid::PortGrainGeometry geometry{s.x_aft, s.x_fwd, g.outer_radius, g.port_radius, g.density,
                                          g.rate_coefficient, g.pressure_exponent, g.burn_ends};
  fluid::PortBurnOptions options;
  options.stations = g.stations;
  {
    // The stations on element nodes of the segment (every m-th, about grain.stations
    // intervals): no element then holds a station inside, and M(t) keeps the elements' fast
    // path (docs/grains.md Sec. 4.6).
    std::vector<fem::SegmentDivision> divisions;
    for (const SegmentSpec& q : d.segments) divisions.push_back({q.length, q.elements, q.grading});
    const fem::Mesh mesh = fem::make_mesh(divisions);
    const int k = static_cast<int>(&s - d.segments.data());
    std::vector<double> nodes;
    for (const auto& el : mesh.elements) {
      if (el.segment != k) continue;
      if (nodes.empty()) nodes.push_back(mesh.x[el.n0]);
      nodes.push_back(mesh.x[el.n1]);
    }
    const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(s.elements / g.stations));
    for (std::size_t i = 0; i < nodes.size(); i += every) options.station_points.push_back(nodes[i]);
    if (options.station_points.back() != nodes.back()) options.station_points.push_back(nodes.back());
    options.station_points.front() = s.x_aft;
    options.station_points.back() = s.x_fwd;
  }
  const ParameterKeys names{{"throat_area", "flow.throat_area"},
                            {"characteristic_velocity", "gas.characteristic_velocity"},
                            {"chamber_pressure", "flow.chamber_pressure"},
                            {"gamma", "gas.gamma"},
                            {"R", "gas.R"},
                            {"chamber_temperature", "gas.chamber_temperature"}};
  const double c_star = d.flow.characteristic_velocity.value_or(fluid::ideal_characteristic_velocity(m.gas));
  auto burn = with_deck_keys(names, g.key, [&] {
    return std::make_shared<const fluid::PortBurn>(geometry, m.gas, m.nozzle.throat_area, c_star,
                                                   d.flow.equilibrium() ? nullptr : m.pressure, options);
  });
  const fluid::PortBurnHistory h = with_deck_keys(names, g.key, [&] { return burn->integrate(); });
  fem::PortGrainHistory fh;
  fh.stations = h.stations;
  fh.dt = h.dt;
  fh.radius = h.radius;
  fh.radius_rate = h.radius_rate;
  fh.face_aft = h.face_aft;
  fh.face_aft_rate = h.face_aft_rate;
  fh.face_fwd = h.face_fwd;
  fh.face_fwd_rate = h.face_fwd_rate;
  fh.aft_face_burns = g.burn_ends == fluid::BurnEnds::aft || g.burn_ends == fluid::BurnEnds::both;
  fh.fwd_face_burns = g.burn_ends == fluid::BurnEnds::forward || g.burn_ends == fluid::BurnEnds::both;
  fh.burned_out = h.burned_out;
  auto port = with_deck_keys({}, g.key, [&] { return std::make_shared<const fem::PortGrain>(g.outer_radius, g.density, std::move(fh)); });
  g.port = port;
  g.model = port;
  g.burn = burn;
  if (d.flow.equilibrium()) {
    // The rows' p_c, linear between them, ending at zero at the grain's burnout (inside the
    // last row interval).
    std::vector<double> times = h.times, p = h.chamber_pressure;
    if (std::isfinite(port->burnout_time()) && times.size() > 2 && port->burnout_time() > times[times.size() - 2]) {
      times.back() = port->burnout_time();
      p.back() = 0.0;
    }
    m.pressure = std::make_shared<const fluid::TabulatedPressure>(std::move(times), std::move(p));
  }
  // The nozzle sees the port's area at the grain's aft end, the closure at its forward end.
  const double xa = s.x_aft, xf = s.x_fwd;
  m.flow_area_history = [port, xa](double t) { const double r = port->port_radius(xa, t); return std::numbers::pi * r * r; };
  m.closure_flow_area_history = [port, xf](double t) { const double r = port->port_radius(xf, t); return std::numbers::pi * r * r; };
}

// Grading beyond a factor of 1000 between end and middle elements makes the element
// matrices differ by 1e9 or more in scale (beam stiffness goes as h^-3): refused.
double graded(const std::string& key, double v) {
  positive(key, v);
  if (v > 1000.0 || v < 1e-3) throw InputError(key, format_value(v), "must lie in [0.001, 1000]");
  return v;
}

// model.flight and the planar model's initial rates (docs/planar.md); the rates belong to
// the planar model only, so a straight-path deck that gives one is refused.
void read_planar_flight(DeckReader& r, Deck& d) {
  d.model.flight = choice(r, "model.flight", dyn::FlightModel::straight);
  for (const char* key : {"flight.theta_rate0", "flight.lateral_velocity0"}) {
    const std::optional<double> v = r.number(key);
    if (!v) continue;
    if (!std::isfinite(*v)) throw InputError(key, format_value(*v), "must be finite");
    if (d.model.flight != dyn::FlightModel::planar && *v != 0.0)
      throw InputError(key, format_value(*v), "needs model.flight = \"planar\" (the straight path has no attitude motion)");
    (std::string_view(key) == "flight.theta_rate0" ? d.flight.theta_rate0 : d.flight.lateral_velocity0) = *v;
  }
}

SegmentSpec read_section(DeckReader& r, const std::string& p) {
  SegmentSpec s;
  s.length = positive(p + ".length", r.require_number(p + ".length"));
  s.E = positive(p + ".E", r.require_number(p + ".E"));
  s.area = positive(p + ".area", r.require_number(p + ".area"));
  s.I = positive(p + ".I", r.require_number(p + ".I"));
  s.case_mass = non_negative(p + ".case_mass", r.number(p + ".case_mass").value_or(0.0));
  return s;
}

}  // namespace

dyn::IntegratorParameters integrator_parameters(const SolverSpec& s) {
  dyn::IntegratorParameters p;
  p.beta = s.beta;
  p.gamma = s.gamma;
  p.alpha = s.alpha;
  p.rho_inf = s.rho_inf;
  p.options.safety = s.safety;
  return p;
}

std::string GrainSpec::mass_key() const {
  switch (kind) {
    case GrainKind::uniform: return from_m0 ? "m0" : "propellant_mass";
    case GrainKind::table: return "mass";
    case GrainKind::tapered: return mass_aft <= mass_fwd ? "propellant_mass_aft" : "propellant_mass_fwd";
    case GrainKind::end_burner: return "propellant_mass";
    case GrainKind::port: return "port_radius";
  }
  return "propellant_mass";
}

double GrainSpec::burnout_time() const {
  if (model) return model->burnout_time();
  return burn_rate > 0.0 ? propellant_mass / burn_rate : std::numeric_limits<double>::infinity();
}

std::string Deck::elements_key(std::size_t k) const {
  return short_form ? "mesh.elements" : "segment." + std::to_string(k) + ".elements";
}

double Deck::length() const {
  double L = 0.0;
  for (const auto& s : segments) L += s.length;
  return L;
}

void Deck::check_mass_positive_until(double t, const std::string& key) const {
  if (flow.mass_flow && flow_context.propellant_mass > 0.0 &&
      flow.mass_flow->total() >= flow_context.propellant_mass) {
    const double tb = flow.mass_flow->time_to_burn(flow_context.propellant_mass);
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (segments[k].case_mass <= 0.0 && segments[k].grain.propellant_mass > 0.0 && t >= tb) {
        throw InputError(key, format_value(t), "the mass per length of segment " + std::to_string(k) +
                                                   " vanishes at t = " + format_value(tb) +
                                                   " (the flow history exhausts the grain, no case mass)");
      }
    }
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& s = segments[k];
    if (s.case_mass > 0.0) continue;
    if (!s.grain.uniform()) {
      // Burning out point by point, the grain leaves a massless stretch from its first
      // burnout on (a table's first row with a zero on the segment, the tapered grain's
      // earlier end).
      const double tv = s.grain.model->depletion_time();
      if (t >= tv) {
        throw InputError(key, format_value(t),
                         "the mass per length of segment " + std::to_string(k) + " vanishes at t = " + format_value(tv) +
                             " (where the " + std::string(option_name(s.grain.kind)) + " grain [" + s.grain.key +
                             "] first burns out, with no case mass); end before it or give a case mass");
      }
      continue;
    }
    if (s.grain.burn_rate <= 0.0) continue;
    const double tb = s.grain.propellant_mass / s.grain.burn_rate;
    if (t >= tb) {
      throw InputError(key, format_value(t),
                       "the mass per length of segment " + std::to_string(k) +
                           " vanishes at t = " + format_value(tb) +
                           " (burnout with no case mass); end before it or give a case mass");
    }
  }
}

Deck parse_deck(toml::table root, const std::vector<std::string>& overrides,
                const std::string& path) {
  for (const auto& o : overrides) apply_override(root, o);
  DeckReader r(root);
  Deck d;
  d.path = path;

  const int nseg = r.table_count("segment");
  const bool short_form = r.has("body");
  d.short_form = short_form;
  if (short_form && nseg > 0) {
    throw InputError("segment", "", "give either [body] (one uniform segment) or [[segment]] tables, not both");
  }
  if (!short_form && nseg == 0) throw InputError("body", "", "missing: the deck needs [body] or [[segment]] tables");
  if (short_form) {
    SegmentSpec s = read_section(r, "body");
    s.elements = count_at_least(r, "mesh.elements", 20, 1);
    s.grading = graded("mesh.grading", r.number("mesh.grading").value_or(1.0));
    s.grain = read_grain(r, "grain", s.case_mass, "body.case_mass", s.length);
    d.segments.push_back(s);
  } else {
    const bool shared_grain = r.has("grain");
    for (int k = 0; k < nseg; ++k) {
      const std::string p = "segment." + std::to_string(k);
      SegmentSpec s = read_section(r, p);
      s.elements = count_at_least(r, p + ".elements", 10, 1);
      s.grading = graded(p + ".grading", r.number(p + ".grading").value_or(1.0));
      const bool own = r.has(p + ".grain");
      s.grain = read_grain(r, own || !shared_grain ? p + ".grain" : "grain", s.case_mass, p + ".case_mass", s.length);
      s.own_grain = own || !shared_grain;
      d.segments.push_back(s);
    }
    if (r.has("mesh.elements")) {
      throw InputError("mesh.elements", "", "applies to the [body] form; give segment.N.elements instead");
    }
  }

  const double L = d.length();
  // The segments' places on the body axis, aft to forward, then the grains that need them.
  double x_aft = -0.5 * L;
  for (SegmentSpec& s : d.segments) {
    s.x_aft = x_aft;
    x_aft += s.length;
    s.x_fwd = &s == &d.segments.back() ? 0.5 * L : x_aft;
    build_grain_model(s);
  }
  const int npm = r.table_count("point_mass");
  for (int k = 0; k < npm; ++k) {
    const std::string p = "point_mass." + std::to_string(k);
    PointMassSpec pm;
    pm.mass = positive(p + ".mass", r.require_number(p + ".mass"));
    pm.inertia = non_negative(p + ".inertia", r.number(p + ".inertia").value_or(0.0));
    pm.x = r.require_number(p + ".x");
    if (std::abs(pm.x) > 0.5 * L * (1 + 1e-12)) {
      throw InputError(p + ".x", format_value(pm.x), "outside the body [-L/2, L/2] = [" +
                                                        format_value(-L / 2) + ", " + format_value(L / 2) + "]");
    }
    d.point_masses.push_back(pm);
  }

  d.mesh.quadrature_points = count_at_least(r, "mesh.quadrature_points", 5, 1);
  if (d.mesh.quadrature_points > 32) throw InputError("mesh.quadrature_points", std::to_string(d.mesh.quadrature_points), "must be at most 32");
  d.mesh.mass = choice(r, "mesh.mass", fem::MassScheme::consistent);

  d.flow_context.length = L;
  d.flow_context.grain_burnout_time = std::numeric_limits<double>::infinity();
  SegmentSpec* port = port_segment(d);
  if (port) {
    d.flow_context.port_flow_area = std::numbers::pi * port->grain.port_radius * port->grain.port_radius;
    d.flow_context.port_key = port->grain.key + ".port_radius";
  }
  auto grain_totals = [&d] {
    double latest = 0.0;
    d.flow_context.propellant_mass = 0.0;
    for (const auto& s : d.segments) {
      d.flow_context.propellant_mass += s.grain.propellant_mass * s.length;
      if (std::isfinite(s.grain.burnout_time())) latest = std::max(latest, s.grain.burnout_time());
    }
    if (latest > 0.0) d.flow_context.grain_burnout_time = latest;
  };
  grain_totals();
  d.flow = read_flow(r, d.flow_context);
  if (port) {
    build_port_grain(d, *port);
    grain_totals();
  }
  if (d.flow.mass_flow) {
    // One source of truth: a mass-flow history drives the grain's burning, so what leaves
    // the grain passes the nozzle exactly; a grain burn rate beside it would be a second.
    for (std::size_t k = 0; k < d.segments.size(); ++k) {
      const GrainSpec& g = d.segments[k].grain;
      if (g.burn_rate > 0.0 || !g.uniform()) {
        throw InputError("flow.mass_flow.shape", "\"" + d.flow.mass_flow_shape + "\"",
                         "a mass-flow history and " +
                             (g.uniform() ? std::string("a grain burn rate") : g.key + ".kind = \"" + std::string(option_name(g.kind)) + "\"") +
                             " (segment " + std::to_string(k) + ") are two sources of the burn; give one");
      }
    }
  }

  d.flight.gravity = non_negative("flight.gravity", r.number("flight.gravity").value_or(0.0));
  d.flight.theta0_deg = r.number("flight.theta0_deg").value_or(90.0);
  if (!std::isfinite(d.flight.theta0_deg) || std::abs(d.flight.theta0_deg) > 360.0)
    throw InputError("flight.theta0_deg", format_value(d.flight.theta0_deg), "must be a finite angle in [-360, 360] degrees");

  d.model.axial_force = choice(r, "model.axial_force", AxialForceModel::dynamic);
  d.model.pressure_tension = choice(r, "model.pressure_tension", PressureTension::wall);
  d.flow.model.distributed.pressure_effective_tension = d.model.pressure_tension == PressureTension::effective;
  d.model.mass_rate_term = r.boolean("model.mass_rate_term").value_or(false);
  read_planar_flight(r, d);
  d.model.end_loads = choice(r, "model.end_loads", EndLoads::axis_fixed);
  d.model.gas_coriolis = r.boolean("model.gas_coriolis").value_or(false);
  // model.pipe_flow applies both of the flow's terms, model.gas_coriolis the Coriolis one alone.
  d.flow.model.distributed.coriolis = d.model.gas_coriolis || d.flow.model.distributed.pipe_flow;

  d.modes.count = count_at_least(r, "modes.count", 6, 1);
  d.modes.time = non_negative("modes.time", r.number("modes.time").value_or(0.0));

  d.solver.method = choice(r, "solver.method", dyn::Method::newmark);
  d.solver.dt = non_negative("solver.dt", r.number("solver.dt").value_or(0.0));
  if (r.has("solver.dt_schedule")) {
    d.solver.dt_times = r.numbers("solver.dt_schedule.times").value_or(std::vector<double>{});
    d.solver.dt_values = r.numbers("solver.dt_schedule.values").value_or(std::vector<double>{});
    const auto& ts = d.solver.dt_times;
    const auto& vs = d.solver.dt_values;
    if (d.solver.dt > 0.0) throw InputError("solver.dt_schedule", "", "give either solver.dt or solver.dt_schedule, not both");
    if (ts.empty() || ts.size() != vs.size())
      throw InputError("solver.dt_schedule.values", std::to_string(vs.size()) + " values",
                       "needs one step per entry of solver.dt_schedule.times (" + std::to_string(ts.size()) + ")");
    if (ts[0] != 0.0) throw InputError("solver.dt_schedule.times", format_value(ts[0]), "must start at 0");
    for (std::size_t i = 1; i < ts.size(); ++i)
      if (!(ts[i] > ts[i - 1])) throw InputError("solver.dt_schedule.times", format_value(ts[i]), "must increase strictly");
    for (double v : vs) positive("solver.dt_schedule.values", v);
  }
  d.solver.t_end = non_negative("solver.t_end", r.number("solver.t_end").value_or(0.0));
  d.solver.beta = r.number("solver.beta").value_or(0.25);
  d.solver.gamma = r.number("solver.gamma").value_or(0.5);
  d.solver.alpha = r.number("solver.alpha").value_or(-0.05);
  d.solver.rho_inf = r.number("solver.rho_inf").value_or(0.8);
  d.solver.safety = r.number("solver.safety").value_or(0.9);
  if (d.mesh.mass == fem::MassScheme::centroid && (d.solver.method == dyn::Method::central_difference ||
                                                   (d.solver.method == dyn::Method::newmark && 2 * d.solver.beta < d.solver.gamma)))
    throw InputError("mesh.mass", "\"centroid\"", "needs an unconditionally stable solver.method: its bar mass is nearly "
                     "singular, so an explicit stable step would be about 6e-5 of h/c (docs/accuracy.md)");
  // The integrator library decides the ranges, in one place (dyn::validate); the names of
  // its parameters are the deck's under [solver].
  const dyn::IntegratorParameters parameters = integrator_parameters(d.solver);
  with_deck_keys({}, "solver", [&] {
    dyn::validate(d.solver.method, parameters);
    // Another scheme's parameter is range-checked too when the deck gives it: a value that
    // scheme refuses is a mistake whatever the method.
    if (r.has("solver.beta") || r.has("solver.gamma")) dyn::validate(dyn::Method::newmark, parameters);
    if (r.has("solver.alpha")) dyn::validate(dyn::Method::hht, parameters);
    if (r.has("solver.rho_inf")) dyn::validate(dyn::Method::generalized_alpha, parameters);
  });
  d.solver.max_steps = r.integer("solver.max_steps").value_or(d.solver.max_steps);
  if (d.solver.max_steps < 1) throw InputError("solver.max_steps", std::to_string(d.solver.max_steps), "must be at least 1");

  d.output.every = count_at_least(r, "output.every", 1, 1);
  d.output.shape_times = r.numbers("output.shape_times").value_or(std::vector<double>{});
  for (double t : d.output.shape_times) non_negative("output.shape_times", t);
  d.output.vtk = r.boolean("output.vtk").value_or(false);
  d.output.vtk_every = count_at_least(r, "output.vtk_every", 0, 0);
  if (d.output.vtk_every > 0 && !d.output.vtk) {
    throw InputError("output.vtk_every", std::to_string(d.output.vtk_every), "needs output.vtk = true");
  }
  d.output.frame = choice(r, "output.frame", OutputFrame::mean_axes);

  d.initial.lateral_mode = count_at_least(r, "initial.lateral_mode", 0, 0);
  d.initial.lateral_amplitude = r.number("initial.lateral_amplitude").value_or(0.0);

  d.series.terms = count_at_least(r, "series.terms", 20, 1);
  d.series.lateral_terms = count_at_least(r, "series.lateral_terms", 2, 1);
  // Upper bounds keep the series' cost sane: the Frobenius re-expansion step shrinks with the
  // highest coupled frequency, so the work grows like (terms)^2 x (lateral terms)^2.
  if (d.series.terms > 1000) throw InputError("series.terms", std::to_string(d.series.terms), "must be at most 1000");
  if (d.series.lateral_terms > 20) throw InputError("series.lateral_terms", std::to_string(d.series.lateral_terms), "must be at most 20");
  d.series.form = choice(r, "series.form", series::AxialForm::exact);

  r.reject_unknown();
  // What the values imply, before anything the size of the mesh is built.
  check_memory(d);
  check_derived_quantities(d);
  return d;
}

Deck load_deck(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = read_toml_file(path, "DECK");
  return parse_deck(std::move(root), overrides, path);
}

}  // namespace vmbeam::app
