#include "apps/deck_flow.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "apps/input_error.h"
#include "fluid/end_forces.h"
#include "fluid/gas.h"
#include "fluid/pressure_history.h"

namespace vmbeam::app {

namespace {

const std::string kPressure = "flow.chamber_pressure";
const std::string kMassFlow = "flow.mass_flow";

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// flow.chamber_pressure: a number, { times, values } or { p0, amplitude, frequency, phase }.
std::shared_ptr<const fluid::PressureHistory> read_base_pressure(DeckReader& r, std::string& form) {
  const bool table = r.has(kPressure + ".times") || r.has(kPressure + ".values");
  bool oscillating = false;
  for (const char* k : {".p0", ".amplitude", ".frequency", ".phase"})
    oscillating = oscillating || r.has(kPressure + k);
  if (table && oscillating) {
    throw InputError(kPressure, "",
                     "give either times and values (a table) or p0, amplitude and frequency "
                     "(an oscillation), not both");
  }
  if (table) {
    form = "table";
    auto times = r.numbers(kPressure + ".times");
    auto values = r.numbers(kPressure + ".values");
    if (!times) throw InputError(kPressure + ".times", "", "missing; a pressure table needs times and values");
    if (!values) throw InputError(kPressure + ".values", "", "missing; a pressure table needs times and values");
    const ParameterKeys names{{"times", kPressure + ".times"}, {"values", kPressure + ".values"}};
    return with_deck_keys(names, kPressure, [&] {
      return std::make_shared<const fluid::TabulatedPressure>(std::move(*times), std::move(*values));
    });
  }
  if (oscillating) {
    form = "oscillating";
    const double p0 = r.require_number(kPressure + ".p0");
    const double eps = r.require_number(kPressure + ".amplitude");
    const double omega = r.require_number(kPressure + ".frequency");
    const double phase = r.number(kPressure + ".phase").value_or(0.0);
    const ParameterKeys names{{"chamber_pressure", kPressure + ".p0"},
                      {"amplitude", kPressure + ".amplitude"},
                      {"frequency", kPressure + ".frequency"},
                      {"phase", kPressure + ".phase"}};
    return with_deck_keys(names, kPressure, [&] {
      return std::make_shared<const fluid::OscillatingPressure>(p0, eps, omega, phase);
    });
  }
  form = "constant";
  const std::string forms =
      "a pressure, a table { times = [...], values = [...] }, { p0, amplitude, frequency, phase } or "
      "\"equilibrium\" (with a port grain)";
  if (!r.has(kPressure)) throw InputError(kPressure, "", "missing; give " + forms);
  if (r.is_string(kPressure) && r.string(kPressure) == std::optional<std::string>("equilibrium")) {
    // The history follows from the port grain's burn (docs/grains.md Sec. 4); a placeholder
    // until the deck has integrated it.
    form = "equilibrium";
    return std::make_shared<const fluid::ConstantPressure>(0.0);
  }
  if (!r.is_number(kPressure)) throw InputError(kPressure, r.value_text(kPressure), "must be " + forms);
  const double p = non_negative(kPressure, *r.number(kPressure));
  return std::make_shared<const fluid::ConstantPressure>(p);
}

// The chamber pressure with the optional ignition and tail-off ramps.
std::shared_ptr<const fluid::PressureHistory> read_pressure(DeckReader& r, std::string& form) {
  auto base = read_base_pressure(r, form);
  const auto ignition = r.number("flow.ignition_time");
  const auto tail_start = r.number("flow.tail_off_start");
  const auto tail_end = r.number("flow.tail_off_end");
  if (form == "equilibrium" && (ignition || tail_start || tail_end)) {
    const std::string k = ignition ? "flow.ignition_time" : tail_start ? "flow.tail_off_start" : "flow.tail_off_end";
    throw InputError(k, format_value(ignition ? *ignition : tail_start ? *tail_start : *tail_end),
                     "not with flow.chamber_pressure = \"equilibrium\": the grain's burn sets the whole history");
  }
  if (tail_start && !tail_end) {
    throw InputError("flow.tail_off_end", "", "missing; flow.tail_off_start = " + format_value(*tail_start) +
                                                  " needs the end of the tail-off");
  }
  if (tail_end && !tail_start) {
    throw InputError("flow.tail_off_start", "", "missing; flow.tail_off_end = " + format_value(*tail_end) +
                                                    " needs the start of the tail-off");
  }
  if (!ignition && !tail_start) return base;
  const double inf = std::numeric_limits<double>::infinity();
  const ParameterKeys names{{"ignition_time", "flow.ignition_time"},
                    {"tail_off_start", "flow.tail_off_start"},
                    {"tail_off_end", "flow.tail_off_end"}};
  return with_deck_keys(names, "flow", [&] {
    return std::make_shared<const fluid::RampedPressure>(std::move(base), ignition.value_or(0.0),
                                                         tail_start.value_or(inf), tail_end.value_or(inf));
  });
}

// A key that may be a number or a string; nullopt for both when absent.
struct NumberOrString {
  std::optional<double> number;
  std::optional<std::string> text;
};

NumberOrString number_or_string(DeckReader& r, const std::string& key, const std::string& what) {
  NumberOrString v;
  if (!r.has(key)) {
    r.number(key);  // marks it read
    return v;
  }
  if (r.is_number(key)) v.number = r.number(key);
  else if (r.is_string(key)) v.text = r.string(key);
  else throw InputError(key, r.value_text(key), "must be " + what);
  return v;
}

fluid::ThrustModel read_thrust_model(DeckReader& r, const fluid::GasProperties& gas, bool& sonic) {
  const std::string kn = "flow.nozzle_coefficient";
  const std::string cf = "flow.thrust_coefficient";
  const NumberOrString k = number_or_string(r, kn, "a number in [0, 1] or \"sonic\"");
  const auto c = r.number(cf);
  sonic = false;
  if ((k.number || k.text) && c) {
    throw InputError(cf, format_value(*c), "give either " + kn + " (k_N, the paper's nozzle model) or " + cf +
                                               " (C_F, T = C_F p A_T), not both");
  }
  if (c) return fluid::ThrustCoefficient{positive(cf, *c)};
  if (k.text) {
    if (*k.text != "sonic") throw InputError(kn, quoted(*k.text), "must be a number in [0, 1] or \"sonic\"");
    sonic = true;
    return fluid::NozzleCoefficient{fluid::nozzle_coefficient_from_sonic_ratio(gas.gamma)};
  }
  if (k.number) {
    if (!std::isfinite(*k.number) || *k.number < 0.0 || *k.number > 1.0)
      throw InputError(kn, format_value(*k.number), "must lie in [0, 1]");
    return fluid::NozzleCoefficient{*k.number};
  }
  return fluid::NozzleCoefficient{};
}

fluid::GasProperties read_gas(DeckReader& r) {
  fluid::GasProperties gas;
  gas.gamma = r.number("gas.gamma").value_or(gas.gamma);
  gas.R = r.number("gas.R").value_or(gas.R);
  gas.chamber_temperature = r.number("gas.chamber_temperature").value_or(gas.chamber_temperature);
  r.number("gas.characteristic_velocity");  // read with the pressure form in read_flow
  const ParameterKeys names{{"gamma", "gas.gamma"}, {"R", "gas.R"}, {"chamber_temperature", "gas.chamber_temperature"}};
  with_deck_keys(names, "gas", [&] { fluid::validate(gas); });
  return gas;
}

// flow.gimbal_angle as a number (a constant angle) or a table {times, values} (a schedule).
void read_gimbal(DeckReader& r, fluid::FlowModel& m) {
  fluid::Gimbal& g = m.gimbal;
  const std::string key = "flow.gimbal_angle";
  if (r.has(key) && !r.is_number(key)) {
    if (!r.has(key + ".times") && !r.has(key + ".values"))
      throw InputError(key, r.value_text(key), "must be an angle in radians or a table with times and values");
    m.gimbal_times = r.numbers(key + ".times").value_or(std::vector<double>{});
    m.gimbal_values = r.numbers(key + ".values").value_or(std::vector<double>{});
    if (m.gimbal_times.empty()) throw InputError(key + ".times", "", "needed with " + key + ".values");
  } else {
    g.angle = r.number(key).value_or(0.0);
  }
  const std::string model = r.string("flow.gimbal_model").value_or("jet-momentum");
  if (model == "jet-momentum") g.model = fluid::GimbalModel::jet_momentum;
  else if (model == "thrust-vector") g.model = fluid::GimbalModel::thrust_vector;
  else throw InputError("flow.gimbal_model", quoted(model), "must be one of jet-momentum | thrust-vector");
  with_deck_keys({}, "flow", [&] { fluid::validate(g); });
}

// flow.mass_flow.*: the whole motor's mdot(t) (Fig. 4.1), or nullopt when the deck gives none.
std::optional<fluid::MassFlowHistory> read_mass_flow(DeckReader& r, const FlowContext& ctx,
                                                     std::string& shape_out) {
  const std::vector<std::string> all{"rate", "burn_time", "rise_time", "fall_time", "times", "values"};
  const std::string shape_key = kMassFlow + ".shape";
  bool any = r.has(shape_key);
  for (const auto& k : all) any = any || r.has(kMassFlow + "." + k);
  if (!any) {
    r.string(shape_key);
    if (r.has(kMassFlow)) {
      throw InputError(kMassFlow, "", "must be a table with shape = \"rectangular\" | \"trapezoidal\" | \"table\" "
                                      "and the parameters of that shape");
    }
    return std::nullopt;
  }
  const auto shape = r.string(shape_key);
  if (!shape) {
    throw InputError(shape_key, "", "missing; give \"rectangular\", \"trapezoidal\" or \"table\"");
  }
  std::vector<std::string> needs;
  if (*shape == "rectangular") needs = {"rate", "burn_time"};
  else if (*shape == "trapezoidal") needs = {"rate", "burn_time", "rise_time", "fall_time"};
  else if (*shape == "table") needs = {"times", "values"};
  else throw InputError(shape_key, quoted(*shape), "must be one of rectangular | trapezoidal | table");
  std::string list;
  for (const auto& k : needs) list += (list.empty() ? "" : ", ") + kMassFlow + "." + k;
  for (const auto& k : all) {
    const bool needed = std::find(needs.begin(), needs.end(), k) != needs.end();
    if (!needed && r.has(kMassFlow + "." + k)) {
      throw InputError(kMassFlow + "." + k, "", "not used by " + shape_key + " = " + quoted(*shape) +
                                                    " (it takes " + list + ")");
    }
  }
  auto need = [&](const std::string& k) { return r.require_number(kMassFlow + "." + k); };
  auto need_array = [&](const std::string& k) {
    auto v = r.numbers(kMassFlow + "." + k);
    if (!v) throw InputError(kMassFlow + "." + k, "", "missing; " + shape_key + " = \"table\" needs " + list);
    return *v;
  };
  const ParameterKeys names{{"mass_flow_rate", kMassFlow + ".rate"},
                    {"peak_mass_flow_rate", kMassFlow + ".rate"},
                    {"burn_time", kMassFlow + ".burn_time"},
                    {"rise_time", kMassFlow + ".rise_time"},
                    {"fall_time", kMassFlow + ".fall_time"},
                    {"times", kMassFlow + ".times"},
                    {"values", kMassFlow + ".values"}};
  std::optional<fluid::MassFlowHistory> h;
  std::string budget_key = kMassFlow + ".rate";
  std::string budget_value;
  if (*shape == "rectangular") {
    const double rate = need("rate"), tb = need("burn_time");
    h = with_deck_keys(names, kMassFlow, [&] { return fluid::MassFlowHistory::rectangular(rate, tb); });
    budget_value = format_value(rate);
  } else if (*shape == "trapezoidal") {
    const double rate = need("rate"), tb = need("burn_time"), rise = need("rise_time"), fall = need("fall_time");
    h = with_deck_keys(names, kMassFlow, [&] { return fluid::MassFlowHistory::trapezoidal(rate, tb, rise, fall); });
    budget_value = format_value(rate);
  } else {
    auto times = need_array("times");
    auto values = need_array("values");
    h = with_deck_keys(names, kMassFlow, [&] { return fluid::MassFlowHistory::tabulated(std::move(times), std::move(values)); });
    budget_key = kMassFlow + ".values";
  }
  shape_out = *shape;
  try {
    fluid::check_propellant_budget(*h, ctx.propellant_mass);
  } catch (const numerics::ParameterError&) {
    throw InputError(budget_key, budget_value,
                     "the flow history burns " + format_value(h->total()) +
                         ", more propellant than the grain holds (" + format_value(ctx.propellant_mass) +
                         ", the sum over segments of propellant per length x length)");
  }
  return h;
}

}  // namespace

FlowDeck read_flow(DeckReader& r, const FlowContext& ctx) {
  FlowDeck f;
  fluid::FlowModel& m = f.model;

  if (ctx.port_flow_area > 0.0) {
    // A port grain's bore is the flow passage: its area is pi r^2 of the grain, not a key.
    if (r.has("flow.flow_area")) {
      throw InputError("flow.flow_area", format_value(r.number("flow.flow_area").value_or(0.0)),
                       "not with a port grain: the flow area is the port's, pi " + ctx.port_key + "^2 = " +
                           format_value(ctx.port_flow_area) + " at t = 0, growing as the port burns");
    }
    m.nozzle.flow_area = ctx.port_flow_area;
  } else {
    m.nozzle.flow_area = positive("flow.flow_area", r.require_number("flow.flow_area"));
  }
  m.nozzle.throat_area = positive("flow.throat_area", r.require_number("flow.throat_area"));
  if (ctx.port_flow_area > 0.0 && m.nozzle.throat_area > m.nozzle.flow_area) {
    throw InputError("flow.throat_area", format_value(m.nozzle.throat_area),
                     "larger than the port area pi " + ctx.port_key + "^2 = " + format_value(m.nozzle.flow_area) +
                         " (the nozzle must converge to its throat)");
  }
  if (m.nozzle.throat_area > m.nozzle.flow_area) {
    throw InputError("flow.throat_area", format_value(m.nozzle.throat_area),
                     "larger than flow.flow_area = " + format_value(m.nozzle.flow_area) +
                         " (the nozzle must converge to its throat)");
  }
  m.pressure = read_pressure(r, f.pressure_form);

  m.gas = read_gas(r);
  m.thrust_model = read_thrust_model(r, m.gas, f.nozzle_coefficient_sonic);
  read_gimbal(r, m);

  m.friction.factor = non_negative("flow.friction_factor", r.number("flow.friction_factor").value_or(m.friction.factor));
  m.friction.hydraulic_diameter =
      non_negative("flow.hydraulic_diameter", r.number("flow.hydraulic_diameter").value_or(m.friction.hydraulic_diameter));
  m.limits.mach_limit = positive("flow.mach_limit", r.number("flow.mach_limit").value_or(m.limits.mach_limit));
  m.limits.pressure_drop_limit =
      positive("flow.pressure_drop_limit", r.number("flow.pressure_drop_limit").value_or(m.limits.pressure_drop_limit));
  if (m.limits.pressure_drop_limit > 1.0) {
    throw InputError("flow.pressure_drop_limit", format_value(m.limits.pressure_drop_limit),
                     "must be at most 1 (a fraction of the chamber pressure)");
  }

  m.distributed.pipe_flow = r.boolean("model.pipe_flow").value_or(false);
  // m.distributed.pressure_effective_tension is set from model.pressure_tension, which
  // parse_deck reads once with the other model keys.

  f.mass_flow = read_mass_flow(r, ctx, f.mass_flow_shape);

  if (f.equilibrium() && !(ctx.port_flow_area > 0.0)) {
    throw InputError(kPressure, "\"equilibrium\"",
                     "needs a port grain (grain.kind = \"port\"), whose burning surface and burn law set the "
                     "mass balance with the throat");
  }
  if (const auto c = r.number("gas.characteristic_velocity")) {
    if (!f.equilibrium()) {
      throw InputError("gas.characteristic_velocity", format_value(*c),
                       "used only with flow.chamber_pressure = \"equilibrium\" (the throat's mass balance)");
    }
    f.characteristic_velocity = positive("gas.characteristic_velocity", *c);
  }

  const ParameterKeys all{{"flow_area", "flow.flow_area"},
                  {"throat_area", "flow.throat_area"},
                  {"chamber_pressure", kPressure},
                  {"nozzle_coefficient", "flow.nozzle_coefficient"},
                  {"thrust_coefficient", "flow.thrust_coefficient"},
                  {"gamma", "gas.gamma"},
                  {"R", "gas.R"},
                  {"chamber_temperature", "gas.chamber_temperature"},
                  {"gimbal_angle", "flow.gimbal_angle"},
                  {"gimbal_angle.times", "flow.gimbal_angle.times"},
                  {"gimbal_angle.values", "flow.gimbal_angle.values"},
                  {"friction_factor", "flow.friction_factor"},
                  {"hydraulic_diameter", "flow.hydraulic_diameter"},
                  {"mach_limit", "flow.mach_limit"},
                  {"pressure_drop_limit", "flow.pressure_drop_limit"}};
  with_deck_keys(all, "flow", [&] { m.validate(); });
  return f;
}

double nozzle_mass_flow(const FlowDeck& flow, double t, double grain_mass_flow) {
  return flow.mass_flow ? flow.mass_flow->rate(t) : grain_mass_flow;
}

}  // namespace vmbeam::app
