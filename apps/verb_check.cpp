// `vmbeam check`: validate the deck and print the derived quantities.
#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>
#include <numbers>
#include <nlohmann/json.hpp>

#include "apps/deck_modes.h"
#include "apps/flow_report.h"
#include "apps/model_builder.h"
#include "apps/summary_json.h"
#include "apps/verbs.h"
#include "dynamics/frozen_modes.h"
#include "dynamics/planar_flight.h"
#include "dynamics/rocket_loads.h"
#include "fluid/chamber_flow.h"

namespace vmbeam::app {

namespace {

const SegmentSpec* port_segment_of(const Deck& deck) {
  for (const SegmentSpec& s : deck.segments)
    if (s.grain.port) return &s;
  return nullptr;
}

// The flight model and, for the planar one, its rigid equations at t = 0 (docs/planar.md):
// the moment of inertia about the centre of mass, the jet damping D of P.7 and its rate D / I,
// the gimbal's angular acceleration arm F_s / I.
nlohmann::json flight_report(const Deck& deck, const fem::Body& body) {
  nlohmann::json j;
  j["model"] = std::string(option_name(deck.model.flight));
  j["theta0_deg"] = deck.flight.theta0_deg;
  j["gravity"] = deck.flight.gravity;
  const fluid::FlowModel& m = deck.flow.model;
  if (m.gimbal_times.empty()) {
    j["gimbal_angle"] = m.gimbal.angle;
  } else {
    j["gimbal_angle"] = {{"times", m.gimbal_times}, {"values", m.gimbal_values}};
  }
  if (deck.model.flight != dyn::FlightModel::planar) return j;
  j["theta_rate0"] = deck.flight.theta_rate0;
  j["lateral_velocity0"] = deck.flight.lateral_velocity0;
  const dyn::RocketLoads loads(body, flow_model(deck));
  dyn::PlanarFlight flight(body, deck.flight.gravity, deck.flight.theta0_deg);
  const dyn::PlanarDrive d = flight.drive(0.0, loads.at(0.0));
  j["inertia_cm"] = d.inertia;
  j["jet_damping"] = d.jet_damping;
  j["jet_damping_rate"] = d.jet_damping / d.inertia;
  j["gimbal_arm"] = d.arm;
  // The largest angular acceleration the gimbal schedule asks for, at the thrust of t = 0.
  double gmax = 0.0;
  for (double g : m.gimbal_times.empty() ? std::vector<double>{m.gimbal.angle} : m.gimbal_values)
    gmax = std::abs(g) > std::abs(gmax) ? g : gmax;
  fluid::FlowModel at_max = flow_model(deck);
  at_max.gimbal_times.clear();
  at_max.gimbal_values.clear();
  at_max.gimbal.angle = gmax;
  const dyn::RocketLoads loads_max(body, at_max);
  j["gimbal_angular_acceleration"] = d.arm * loads_max.at(0.0).ends.lateral / d.inertia;
  return j;
}

std::string flight_report_text(const nlohmann::json& f) {
  std::string s = fmt::format("  flight model           {} (theta0 {:g} deg", f["model"].get<std::string>(),
                              f["theta0_deg"].get<double>());
  if (f.contains("theta_rate0")) {
    s += fmt::format(", theta' {:g}, Ydot {:g}", f["theta_rate0"].get<double>(), f["lateral_velocity0"].get<double>());
  }
  s += ")\n";
  if (f["gimbal_angle"].is_object()) {
    const auto& t = f["gimbal_angle"]["times"];
    s += fmt::format("  gimbal schedule        {} points over [0, {:g}]\n", t.size(), t.back().get<double>());
  }
  if (f.contains("jet_damping")) {
    s += fmt::format("  moment of inertia      {:.6g}  (about the centre of mass)\n", f["inertia_cm"].get<double>());
    s += fmt::format("  jet damping D, D/I     {:.6g}, {:.6g} per unit time\n", f["jet_damping"].get<double>(),
                     f["jet_damping_rate"].get<double>());
    s += fmt::format("  gimbal angular accel.  {:.6g}  (largest angle, arm {:g})\n",
                     f["gimbal_angular_acceleration"].get<double>(), f["gimbal_arm"].get<double>());
  }
  return s;
}

// The bore's state at time t from the port grain's radii then (docs/grains.md Sec. 4).
fluid::PortBoreState port_bore(const Deck& deck, const SegmentSpec& s, double t) {
  std::vector<double> r;
  s.grain.port->station_radii(t, r);
  return s.grain.burn->bore(t, r, s.grain.port->face_aft(t), s.grain.port->face_fwd(t), deck.flow.model.p(t));
}

// The port grain at ignition, at web burnout (the port first reaches the case wall: the end
// of the full-surface burn) and at burnout: pressures, thrust, burn rates and mass flow.
nlohmann::json port_report(const Deck& deck, const SegmentSpec& s) {
  const fem::PortGrain& g = *s.grain.port;
  nlohmann::json out;
  out["key"] = s.grain.key;
  out["pressure_form"] = deck.flow.pressure_form;
  out["burn_ends"] = std::string(option_name(s.grain.burn_ends));
  out["stations"] = s.grain.stations;
  auto at = [&](double t) {
    const fluid::PortBoreState b = port_bore(deck, s, t);
    const fem::EndForces ends = end_forces(deck, t);
    nlohmann::json j;
    j["time"] = t;
    j["chamber_pressure"] = b.chamber_pressure;
    j["nozzle_pressure"] = b.pressure.front();
    j["thrust"] = ends.thrust();
    // Where nothing burns any more the bore's rates are only its continuation (G4.10).
    const bool burning = b.burning_area > 0.0;
    j["burn_rate_head"] = burning ? b.radius_rate.back() : 0.0;
    j["burn_rate_nozzle"] = burning ? b.radius_rate.front() : 0.0;
    j["mass_flow"] = b.nozzle_mass_flow;
    j["burning_area"] = b.burning_area;
    j["mach_nozzle"] = b.nozzle_mach;
    j["port_radius_aft"] = g.port_radius(s.x_aft, t);
    j["port_radius_fwd"] = g.port_radius(s.x_fwd, t);
    return j;
  };
  out["ignition"] = at(0.0);
  out["web_burnout"] = at(g.web_burnout_time());
  out["burnout"] = at(g.burnout_time());
  return out;
}

std::string port_report_text(const nlohmann::json& j) {
  std::string s = fmt::format("  port grain [{}], chamber pressure {}:\n", j["key"].get<std::string>(),
                              j["pressure_form"].get<std::string>());
  for (const char* k : {"ignition", "web_burnout", "burnout"}) {
    const auto& a = j[k];
    s += fmt::format(
        "    {:<12} t = {:<11.6g} p_c {:.6g}, p_nozzle {:.6g}, thrust {:.6g}, r_dot head {:.6g} nozzle {:.6g}, "
        "mass flow {:.6g}\n",
        k, a["time"].get<double>(), a["chamber_pressure"].get<double>(), a["nozzle_pressure"].get<double>(),
        a["thrust"].get<double>(), a["burn_rate_head"].get<double>(), a["burn_rate_nozzle"].get<double>(),
        a["mass_flow"].get<double>());
  }
  return s;
}

}  // namespace

nlohmann::json check_report(const Deck& deck) {
  const fem::Body body = build_body(deck);
  const double t0 = 0.0;
  const auto mm = body.mass_moments(t0);
  const fem::EndForces ends = end_forces(deck, t0);
  const double accel = ends.thrust() / mm.mass;

  nlohmann::json j;
  j["deck"] = deck.path;
  j["length"] = deck.length();
  j["elements"] = body.mesh().element_count();
  j["mass_total"] = mm.mass;
  j["center_of_mass"] = mm.first / mm.mass;
  const double tb = body.burnout_time();
  j["burnout_time"] = std::isfinite(tb) ? nlohmann::json(tb) : nlohmann::json(nullptr);
  j["mass_at_burnout"] = std::isfinite(tb) ? nlohmann::json(body.mass_moments(tb).mass) : nlohmann::json(nullptr);
  j["grains"] = grain_report(deck, body);
  nlohmann::json ws = nlohmann::json::array();
  double wave_speed = 0.0;
  for (int k = 0; k < body.segment_count(); ++k) {
    const auto& s = deck.segments[k];
    // The largest in the segment: where its mass per length is smallest.
    const double c = std::sqrt(s.E * s.area / (s.case_mass + s.grain.propellant_mass_min));
    ws.push_back(c);
    wave_speed = std::max(wave_speed, c);
  }
  j["wave_speed"] = wave_speed;
  j["wave_speed_by_segment"] = ws;
  j["forward_force"] = ends.forward;
  j["nozzle_force"] = ends.nozzle;
  j["thrust"] = ends.thrust();
  j["rigid_acceleration"] = accel - deck.flight.gravity * std::sin(deck.flight.theta0_deg * std::numbers::pi / 180.0);
  j["rigid_acceleration_g"] = deck.flight.gravity > 0.0 ? nlohmann::json(j["rigid_acceleration"].get<double>() / deck.flight.gravity) : nlohmann::json(nullptr);
  j["static_elongation"] = fem::static_elongation(body, t0, ends, deck.mesh.quadrature_points);
  {
    fem::StructuralMatrices sm(body, fem::Field::axial, mass_scheme(deck), deck.mesh.quadrature_points);
    const double w_axial = sm.highest_frequency_bound(t0, {});
    fem::StructuralMatrices lat(body, fem::Field::lateral, mass_scheme(deck), deck.mesh.quadrature_points);
    std::vector<double> Pl;
    dyn::lateral_prestress(lat, t0, ends, prestress_model(deck, t0), Pl);
    const double w_lateral = lat.highest_frequency_bound(t0, Pl);
    j["explicit_dt_limit"] = 2.0 / std::max(w_axial, w_lateral);
    j["explicit_dt_limit_axial"] = 2.0 / w_axial;
    j["explicit_dt_limit_lateral"] = 2.0 / w_lateral;
  }
  // The gas feels the whole acceleration T/M (gravity acts on it too, 4.3, 4.13).
  const SegmentSpec* port = port_segment_of(deck);
  if (port) {
    // The gas along the bore from the grain's own burning distribution: what burns forward
    // of x flows past x, the faces' gas entering at the faces (G4.4).
    const fem::Grain& g = *port->grain.model;
    std::vector<double> stations{-0.5 * deck.length()};
    for (double x : port->grain.port->history().stations)
      if (x > stations.back()) stations.push_back(x);
    if (0.5 * deck.length() > stations.back()) stations.push_back(0.5 * deck.length());
    std::vector<std::pair<double, double>> sources;
    for (int k = 0; k < g.point_rate_count(); ++k) sources.emplace_back(g.point_rate(k, t0).x, -g.point_rate(k, t0).rate);
    const double xa = port->x_aft, xf = port->x_fwd;
    const fluid::ChamberFlowProfile profile(
        [&g, xa, xf](double x) { return x >= xa && x <= xf ? std::max(0.0, -g.rate(x, 0.0)) : 0.0; }, stations, 3,
        sources);
    j["flow"] = flow_report(deck.flow, deck.flow_context, t0, profile, ends.thrust() / mm.mass);
    j["port"] = port_report(deck, *port);
  } else {
    j["flow"] = flow_report(deck.flow, deck.flow_context, t0, grain_mass_flow(deck, t0), ends.thrust() / mm.mass);
  }
  j["flight"] = flight_report(deck, body);
  j["mach_max"] = j["flow"]["mach_max"];  // the chamber Mach number, also at the top level
  // The lateral flow terms and end loads that run applies (docs/flow_terms.md).
  j["flow"]["options"]["gas_coriolis"] = deck.model.gas_coriolis;
  j["flow"]["options"]["coriolis"] = deck.flow.model.distributed.coriolis;
  j["flow"]["options"]["end_loads"] = std::string(option_name(deck.model.end_loads));
  const auto modes = deck_frozen_modes(deck, body, t0, 3);
  j["modes"] = modes_json(modes);
  return j;
}

int verb_check(const Deck& deck, const VerbOptions& opt) {
  const nlohmann::json j = check_report(deck);
  if (opt.json) {
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("Deck {} is valid.\n\n", deck.path);
  fmt::print("  length                 {:g}\n  elements               {}\n", deck.length(), j["elements"].get<int>());
  fmt::print("  total mass at t = 0    {:.6g}\n", j["mass_total"].get<double>());
  if (!j["burnout_time"].is_null()) {
    fmt::print("  burnout time           {:.6g}  (mass then {:.6g})\n", j["burnout_time"].get<double>(),
               j["mass_at_burnout"].get<double>());
  }
  fmt::print("{}", grain_report_text(j["grains"]));
  fmt::print("  wave speed sqrt(EA/m)  {:.6g}\n", j["wave_speed"].get<double>());
  fmt::print("  rigid acceleration     {:.6g}", j["rigid_acceleration"].get<double>());
  if (deck.flight.gravity > 0.0) fmt::print("  ({:.5g} g)", j["rigid_acceleration_g"].get<double>());
  fmt::print("\n  static elongation      {:.6g}\n", j["static_elongation"].get<double>());
  fmt::print("  explicit step limit    {:.6g}  (axial {:.6g}, lateral {:.6g})\n", j["explicit_dt_limit"].get<double>(),
             j["explicit_dt_limit_axial"].get<double>(), j["explicit_dt_limit_lateral"].get<double>());
  fmt::print("{}", flow_report_text(j["flow"]));
  fmt::print("{}", flight_report_text(j["flight"]));
  fmt::print("  lateral flow terms     centrifugal m_F v^2 {}, Coriolis 2 m_F v y_xt {}; end loads {}\n",
             deck.flow.model.distributed.pipe_flow ? "on" : "off", deck.flow.model.distributed.coriolis ? "on" : "off",
             j["flow"]["options"]["end_loads"].get<std::string>());
  if (j.contains("port")) fmt::print("{}", port_report_text(j["port"]));
  auto list = [](const nlohmann::json& a) {
    std::string s;
    for (const auto& v : a) s += fmt::format(" {:.6g}", v.get<double>());
    return s;
  };
  fmt::print("  first axial frequencies (rad/time)           {}\n", list(j["modes"]["axial_rad_s"]));
  fmt::print("  first lateral frequencies, unstressed        {}\n", list(j["modes"]["lateral_unstressed_rad_s"]));
  fmt::print("  first lateral frequencies, prestressed       {}\n", list(j["modes"]["lateral_rad_s"]));
  double w_rot = 0.0;  // the rotation is the rigid lateral mode of largest |w^2|
  for (const auto& w : j["modes"]["rigid_modes"]["lateral_rad_s"])
    if (std::abs(w.get<double>()) > std::abs(w_rot)) w_rot = w.get<double>();
  fmt::print("  rigid lateral rotation under the prestress    {:.6g}\n", w_rot);
  return 0;
}

}  // namespace vmbeam::app
