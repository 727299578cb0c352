// The fluid quantities `vmbeam check` prints.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "apps/deck.h"
#include "apps/deck_flow.h"
#include "fem/body.h"
#include "fluid/chamber_flow.h"

namespace vmbeam::app {

/// The internal flow at time t as one JSON object (docs/deck_flow.md, "What check reports"):
/// chamber_pressure, forward_force, nozzle_force, thrust, lateral_force, k_N (used; null for
/// a thrust-coefficient model), k_N_sonic (from gas.gamma), thrust_coefficient, gas {gamma,
/// R, chamber_temperature, density, sound_speed}, mass_flow_total (the nozzle mass flow),
/// mass_flow_choking, gas_velocity_nozzle, mach_max, mach_local_nozzle,
/// pressure_ratio_nozzle, pressure_drop_flow (4.12), pressure_change_noninertial (4.13),
/// pressure_change_friction (4.14), propellant_mass, burnout_time (null if none), warnings
/// (array of strings), ... Quantities that do not exist (a choked chamber) are null.
/// nozzle_mass_flow is Mdot at x = -L/2 (see nozzle_mass_flow() in deck_flow.h), spread
/// uniformly along the chamber for the (4.14) estimate; rigid_acceleration is the axial
/// acceleration the gas feels, X'' + g sin(theta) = T / M (the body force of 4.3, 4.13).
/// Throws std::invalid_argument for ctx.length <= 0 or a negative nozzle mass flow.
nlohmann::json flow_report(const FlowDeck& flow, const FlowContext& ctx, double t,
                           double nozzle_mass_flow, double rigid_acceleration);

/// The same for a grain whose burn is not uniform: profile is Mdot(x) at time t built from
/// the grain (its nozzle_mass_flow() is the whole motor's flow).
nlohmann::json flow_report(const FlowDeck& flow, const FlowContext& ctx, double t,
                           const fluid::ChamberFlowProfile& profile, double rigid_acceleration);

/// Every segment's grain, aft to forward, as a JSON array (README, "check --json"): segment,
/// key (its deck table), kind, propellant_mass (the segment's at t = 0), propellant_center
/// (its centre as a body coordinate; null without propellant), mass_flow (what it burns per
/// unit time at t = 0), burnout_time (null if it does not burn) and depletion_time (the
/// first time a point of it has burned out). `body` is build_body(deck).
nlohmann::json grain_report(const Deck& deck, const fem::Body& body);

/// The grain report as text lines for the human-readable check output.
std::string grain_report_text(const nlohmann::json& report);

/// The report as indented text lines for the human-readable check output; every line,
/// the last included, ends with a newline.
std::string flow_report_text(const nlohmann::json& report);

}  // namespace vmbeam::app
