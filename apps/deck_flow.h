// The internal-flow keys of the deck ([flow], [gas]) read into the fluid model.
#pragma once

#include <optional>
#include <string>

#include "apps/deck_reader.h"
#include "fluid/flow_model.h"
#include "fluid/mass_flow_history.h"

namespace vmbeam::app {

/// What the flow reader needs from the rest of the deck.
struct FlowContext {
  double length = 0.0;              ///< body length L
  /// Total propellant mass of the grain: sum over segments of propellant per length * length.
  double propellant_mass = 0.0;
  /// When the grain's own burn rates exhaust it (infinity if nothing burns).
  double grain_burnout_time = 0.0;
  /// A port grain's initial flow area pi r_p^2 (0: no port grain; flow.flow_area is then
  /// required), and the key of its port radius for messages.
  double port_flow_area = 0.0;
  std::string port_key;
};

/// The internal flow of the deck: the fluid model and, when the deck gives one, the
/// whole-motor mass flow history.
struct FlowDeck {
  /// Pressure history, nozzle, thrust model, gas, gimbal, friction, limits, distributed
  /// options (validated).
  fluid::FlowModel model;
  /// Given by the flow.mass_flow.* keys; empty = the grain's own uniform burn drives the flow.
  std::optional<fluid::MassFlowHistory> mass_flow;
  /// How flow.chamber_pressure was given: "constant", "table", "oscillating" or
  /// "equilibrium" (from the port grain's mass balance with the throat; the history is set
  /// when the grain's burn has been integrated).
  std::string pressure_form = "constant";
  bool equilibrium() const { return pressure_form == "equilibrium"; }
  /// gas.characteristic_velocity, c* of the equilibrium (empty: the ideal value of the gas).
  std::optional<double> characteristic_velocity;
  /// flow.mass_flow.shape ("rectangular", "trapezoidal", "table"), empty without a history.
  std::string mass_flow_shape;
  /// True when flow.nozzle_coefficient = "sonic" (k_N computed from gas.gamma).
  bool nozzle_coefficient_sonic = false;
};

/// Reads flow.*, gas.* and model.pipe_flow (docs/deck_flow.md); every key read is marked
/// used. Throws InputError(key, value, reason) naming the precise deck key, also for what
/// the fluid library rejects (e.g. "flow.chamber_pressure.values[1]").
FlowDeck read_flow(DeckReader& r, const FlowContext& ctx);

/// The whole-motor mass flow at the nozzle entrance at time t: the deck's flow history
/// when it gives one, otherwise grain_mass_flow (the grain's own burn, sum of burn rate
/// per length * length over the segments still burning).
double nozzle_mass_flow(const FlowDeck& flow, double t, double grain_mass_flow);

}  // namespace vmbeam::app
