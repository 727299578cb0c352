#include "apps/flow_report.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "fluid/end_forces.h"
#include "fluid/gas.h"

namespace vmbeam::app {

namespace {

using nlohmann::json;

// Non-finite quantities (a choked chamber, no burnout) are printed as null.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A report number as text: "n/a" for null.
std::string text(const json& v, const char* format = "{:.6g}") {
  return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : std::string("n/a");
}

// The end of the burn of a flow history: the first breakpoint by which all of it has burned.
// A non-negative piecewise-linear rate reaches its total only at the end of its last piece
// of positive area, so this is exact (time_to_burn(total()) loses digits where the rate
// falls to zero at the end).
double history_burnout(const fluid::MassFlowHistory& h) {
  const double total = h.total();
  for (double b : h.breakpoints())
    if (h.burned(b) >= total) return b;
  return h.burnout_time();
}

const char* gimbal_name(fluid::GimbalModel m) {
  return m == fluid::GimbalModel::jet_momentum ? "jet-momentum" : "thrust-vector";
}

}  // namespace

json flow_report(const FlowDeck& flow, const FlowContext& ctx, double t, double nozzle_mass_flow,
                 double rigid_acceleration) {
  if (!(ctx.length > 0.0) || !std::isfinite(ctx.length))
    throw std::invalid_argument("length = " + fmt::format("{}", ctx.length) + ": the chamber needs a positive length");
  // The grain's uniform burn (Sec. 4.1): Mdot(x) = q (L/2 - x), q = Mdot_N / L.
  const double q = nozzle_mass_flow / ctx.length;
  // Two Gauss points integrate Mdot^2 of the (4.14) estimate exactly.
  const fluid::ChamberFlowProfile profile([q](double) { return q; }, {-0.5 * ctx.length, 0.5 * ctx.length}, 2);
  return flow_report(flow, ctx, t, profile, rigid_acceleration);
}

json flow_report(const FlowDeck& flow, const FlowContext& ctx, double t,
                 const fluid::ChamberFlowProfile& profile, double rigid_acceleration) {
  const fluid::FlowModel& m = flow.model;
  std::vector<std::string> warnings;
  const double p = m.p(t);
  const double A_F = m.flow_area(t);
  const double A_T = m.nozzle.throat_area;
  const double mdot = profile.nozzle_mass_flow();

  fluid::EndForces ends;
  const bool jet_gimbal = m.gimbal.angle != 0.0 && m.gimbal.model == fluid::GimbalModel::jet_momentum;
  if (jet_gimbal && mdot > 0.0 && p == 0.0) {
    // No gas carries the flow, so m_F v^2 of (3.27) is undefined; report the forces without it.
    ends = fluid::end_forces(p, {A_F, A_T}, m.thrust_model, m.gimbal, 0.0);
    warnings.push_back(fmt::format(
        "chamber pressure is 0 at t = {} while the grain burns {} per unit time: the gimbal's "
        "jet-momentum force (3.27) is undefined and left out",
        t, mdot));
  } else {
    ends = m.end_forces(t, mdot);
  }
  const fluid::ChamberDiagnostics d = m.diagnostics(t, profile, rigid_acceleration);

  const double k_sonic = fluid::nozzle_coefficient_from_sonic_ratio(m.gas.gamma);
  json k_N = nullptr;
  double C_F = 0.0;
  if (const auto* n = std::get_if<fluid::NozzleCoefficient>(&m.thrust_model)) {
    k_N = n->k_N;
    // T / (p A_T) of (6.20) without the gimbal: A_F / A_T - k_N (A_F / A_T - 1).
    C_F = A_F / A_T - n->k_N * (A_F / A_T - 1.0);
    if (!flow.nozzle_coefficient_sonic && std::abs(n->k_N - k_sonic) > 0.02 * k_sonic) {
      warnings.push_back(fmt::format(
          "flow.nozzle_coefficient k_N = {} differs by {:.3g} % from the sonic value {:.4g} of "
          "gas.gamma = {} (4.17); set flow.nozzle_coefficient = \"sonic\" to use it",
          n->k_N, 100.0 * std::abs(n->k_N - k_sonic) / k_sonic, k_sonic, m.gas.gamma));
    }
  } else {
    C_F = std::get<fluid::ThrustCoefficient>(m.thrust_model).C_F;
    if (ends.nozzle < 0.0) {
      warnings.push_back(fmt::format(
          "the nozzle end pushes the case forward (nozzle force {:.6g} < 0): C_F p A_T exceeds the "
          "closure force p A_F",
          ends.nozzle));
    }
  }

  const double burnout = flow.mass_flow ? history_burnout(*flow.mass_flow) : ctx.grain_burnout_time;
  if (flow.mass_flow && flow.mass_flow->total() < 0.999 * ctx.propellant_mass) {
    warnings.push_back(fmt::format(
        "the flow history burns {:.6g}, {:.3g} % of the {:.6g} the grain holds; the rest is never "
        "burned",
        flow.mass_flow->total(), 100.0 * flow.mass_flow->total() / ctx.propellant_mass,
        ctx.propellant_mass));
  }
  for (const auto& w : d.warnings) warnings.push_back(w);

  json j;
  j["time"] = t;
  j["chamber_pressure"] = p;
  j["pressure_form"] = flow.pressure_form;
  j["flow_area"] = A_F;
  j["throat_area"] = A_T;
  j["forward_force"] = ends.forward;
  j["nozzle_force"] = ends.nozzle;
  j["thrust"] = ends.thrust();
  j["lateral_force"] = ends.lateral;
  j["thrust_model"] = std::holds_alternative<fluid::NozzleCoefficient>(m.thrust_model) ? "nozzle_coefficient"
                                                                                       : "thrust_coefficient";
  j["k_N"] = k_N;
  j["k_N_sonic"] = k_sonic;
  j["k_N_from_gamma"] = flow.nozzle_coefficient_sonic;
  j["thrust_coefficient"] = num(C_F);
  j["gimbal"] = {{"angle", m.gimbal.angle}, {"model", gimbal_name(m.gimbal.model)}};
  j["mass_flow_source"] = flow.mass_flow ? "flow.mass_flow" : "grain";
  j["mass_flow_shape"] = flow.mass_flow ? json(flow.mass_flow_shape) : json(nullptr);
  j["mass_flow_total"] = mdot;
  j["mass_flow_choking"] = num(d.choking_mass_flow);
  j["mass_flow_ratio_choking"] = d.choking_mass_flow > 0.0 ? num(mdot / d.choking_mass_flow) : json(nullptr);
  j["mass_flow_history_total"] = flow.mass_flow ? json(flow.mass_flow->total()) : json(nullptr);
  j["propellant_mass"] = ctx.propellant_mass;
  j["burnout_time"] = num(burnout);
  j["gas"] = {{"gamma", m.gas.gamma},
              {"R", m.gas.R},
              {"chamber_temperature", m.gas.chamber_temperature},
              {"density", d.rho},
              {"sound_speed", d.sound_speed}};
  j["fluid_mass_per_length"] = d.rho * A_F;
  j["gas_velocity_nozzle"] = num(d.nozzle_speed);
  j["mach_max"] = num(d.nozzle_mach);
  j["mach_local_nozzle"] = num(d.nozzle_local_mach);
  j["pressure_ratio_nozzle"] = num(d.nozzle_pressure_ratio);
  j["pressure_drop_flow"] = num(d.flow_acceleration_drop);
  j["acceleration"] = rigid_acceleration;
  j["pressure_change_noninertial"] = num(d.noninertial_change);
  j["pressure_change_friction"] = num(d.friction_drop);
  j["friction"] = {{"factor", m.friction.factor},
                   {"hydraulic_diameter", m.friction.hydraulic_diameter > 0.0
                                              ? m.friction.hydraulic_diameter
                                              : fluid::circular_hydraulic_diameter(A_F)}};
  j["limits"] = {{"mach_limit", m.limits.mach_limit}, {"pressure_drop_limit", m.limits.pressure_drop_limit}};
  j["mach_exceeds_limit"] = d.mach_exceeds_limit;
  j["pressure_drop_exceeds_limit"] = d.pressure_drop_exceeds_limit;
  j["options"] = {{"pipe_flow", m.distributed.pipe_flow},
                  {"pressure_effective_tension", m.distributed.pressure_effective_tension}};
  j["warnings"] = warnings;
  return j;
}

json grain_report(const Deck& deck, const fem::Body& body) {
  json out = json::array();
  for (std::size_t k = 0; k < deck.segments.size(); ++k) {
    const SegmentSpec& s = deck.segments[k];
    const fem::Grain& g = body.segment_grain(static_cast<int>(k));
    const double mass = fem::propellant_mass(g, s.x_aft, s.x_fwd, 0.0);
    json j;
    j["segment"] = k;
    j["key"] = s.grain.key;
    j["kind"] = std::string(option_name(s.grain.kind));
    j["propellant_mass"] = mass;
    j["propellant_center"] = mass > 0.0 ? json(fem::propellant_moment(g, s.x_aft, s.x_fwd, 0.0) / mass) : json(nullptr);
    j["mass_flow"] = -fem::propellant_mass_rate(g, s.x_aft, s.x_fwd, 0.0);
    j["burnout_time"] = num(mass > 0.0 ? g.burnout_time() : std::numeric_limits<double>::infinity());
    j["depletion_time"] = num(mass > 0.0 ? g.depletion_time() : std::numeric_limits<double>::infinity());
    out.push_back(j);
  }
  return out;
}

std::string grain_report_text(const json& report) {
  std::string s;
  for (const auto& j : report) {
    std::string line = fmt::format("  grain of segment {:<6}{} ({}): propellant {}", j["segment"].get<std::size_t>(),
                                   j["key"].get<std::string>(), j["kind"].get<std::string>(), text(j["propellant_mass"]));
    if (j["propellant_center"].is_number()) line += ", centre at x = " + text(j["propellant_center"]);
    if (j["burnout_time"].is_number()) {
      line += ", burns " + text(j["mass_flow"]) + " per unit time at t = 0, burnout at " + text(j["burnout_time"]);
      if (j["depletion_time"].get<double>() < j["burnout_time"].get<double>())
        line += " (first point burned out at " + text(j["depletion_time"]) + ")";
    }
    s += line + "\n";
  }
  return s;
}

std::string flow_report_text(const json& j) {
  std::string s;
  auto line = [&](const std::string& label, const std::string& value) {
    s += fmt::format("  {:<23}{}\n", label, value);
  };
  line("chamber pressure", text(j["chamber_pressure"]) + "  (" + j["pressure_form"].get<std::string>() +
                               ", t = " + text(j["time"]) + ")");
  line("forward closure force", text(j["forward_force"]));
  line("nozzle force", text(j["nozzle_force"]));
  line("thrust", text(j["thrust"]));
  if (j["k_N"].is_number()) {
    line("nozzle coefficient", "k_N " + text(j["k_N"], "{:.5g}") + (j["k_N_from_gamma"].get<bool>() ? " (from gamma)" : "") +
                                   ", sonic value " + text(j["k_N_sonic"], "{:.5g}") + "; C_F " +
                                   text(j["thrust_coefficient"], "{:.5g}"));
  } else {
    line("thrust coefficient", "C_F " + text(j["thrust_coefficient"], "{:.5g}") + " (T = C_F p A_T)");
  }
  if (j["gimbal"]["angle"].get<double>() != 0.0) {
    line("gimbal side force", text(j["lateral_force"]) + "  (" + j["gimbal"]["model"].get<std::string>() +
                                  ", angle " + text(j["gimbal"]["angle"]) + " rad)");
  }
  const bool history = j["mass_flow_source"] != "grain";
  line("nozzle mass flow", text(j["mass_flow_total"]) + "  (" +
                               (history ? "flow.mass_flow " + j["mass_flow_shape"].get<std::string>() : std::string("grain")) +
                               "; choking " + text(j["mass_flow_choking"]) + ")");
  line("propellant mass", text(j["propellant_mass"]) +
                              (j["burnout_time"].is_number() ? "  (burnout at " + text(j["burnout_time"]) + ")" : ""));
  const auto& g = j["gas"];
  line("gas", "gamma " + text(g["gamma"]) + ", R " + text(g["R"]) + ", T " + text(g["chamber_temperature"]) +
                  ", density " + text(g["density"]));
  line("gas speed at nozzle", text(j["gas_velocity_nozzle"]) + "  (Mach " + text(j["mach_max"], "{:.3g}") +
                                  " uniform-chamber, " + text(j["mach_local_nozzle"], "{:.3g}") + " local; limit " +
                                  text(j["limits"]["mach_limit"]) + ")");
  line("flow pressure drop", text(j["pressure_drop_flow"]) + "  (4.12; p_N/p_L " +
                                 text(j["pressure_ratio_nozzle"], "{:.4g}") + ")");
  line("acceleration rise", text(j["pressure_change_noninertial"]) + "  (4.13; a = " + text(j["acceleration"]) + ")");
  line("friction drop", text(j["pressure_change_friction"]) + "  (4.14; f " + text(j["friction"]["factor"]) +
                            ", D_h " + text(j["friction"]["hydraulic_diameter"], "{:.4g}") + ")");
  for (const auto& w : j["warnings"]) s += "  warning: " + w.get<std::string>() + "\n";
  return s;
}

}  // namespace vmbeam::app
