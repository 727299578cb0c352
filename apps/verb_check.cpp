// `vmbeam check`: validate the deck and print the derived quantities.
#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <nlohmann/json.hpp>

#include "apps/deck_modes.h"
#include "apps/flow_report.h"
#include "apps/model_builder.h"
#include "apps/summary_json.h"
#include "apps/verbs.h"
#include "dynamics/frozen_modes.h"

namespace vmbeam::app {

int verb_check(const Deck& deck, const VerbOptions& opt) {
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
  j["flow"] = flow_report(deck.flow, deck.flow_context, t0, grain_mass_flow(deck, t0), ends.thrust() / mm.mass);
  j["mach_max"] = j["flow"]["mach_max"];  // the chamber Mach number, also at the top level
  const auto modes = deck_frozen_modes(deck, body, t0, 3);
  j["modes"] = modes_json(modes);

  if (opt.json) {
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("Deck {} is valid.\n\n", deck.path);
  fmt::print("  length                 {:g}\n  elements               {}\n", deck.length(), body.mesh().element_count());
  fmt::print("  total mass at t = 0    {:.6g}\n", mm.mass);
  if (std::isfinite(tb)) fmt::print("  burnout time           {:.6g}  (mass then {:.6g})\n", tb, j["mass_at_burnout"].get<double>());
  fmt::print("{}", grain_report_text(j["grains"]));
  fmt::print("  wave speed sqrt(EA/m)  {:.6g}\n", wave_speed);
  fmt::print("  rigid acceleration     {:.6g}", j["rigid_acceleration"].get<double>());
  if (deck.flight.gravity > 0.0) fmt::print("  ({:.5g} g)", j["rigid_acceleration_g"].get<double>());
  fmt::print("\n  static elongation      {:.6g}\n", j["static_elongation"].get<double>());
  fmt::print("  explicit step limit    {:.6g}  (axial {:.6g}, lateral {:.6g})\n", j["explicit_dt_limit"].get<double>(),
             j["explicit_dt_limit_axial"].get<double>(), j["explicit_dt_limit_lateral"].get<double>());
  fmt::print("{}", flow_report_text(j["flow"]));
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
