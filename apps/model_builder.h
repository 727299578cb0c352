// Turns a validated deck into the objects the libraries work on.
#pragma once

#include "apps/deck.h"
#include "dynamics/frozen_modes.h"
#include "dynamics/lateral_system.h"
#include "fem/body.h"
#include "fem/quasi_static_force.h"
#include "fem/structural_matrices.h"
#include "fluid/flow_model.h"

namespace vmbeam::app {

/// The element model: one mesh over all segments, their sections, grains (uniform, or the
/// deck's table, tapered and end-burner models) and the point masses.
fem::Body build_body(const Deck& deck);

/// The whole-motor mass flow at the nozzle at time t (the history's, or the grains' burn:
/// minus the rate of their propellant mass).
double grain_mass_flow(const Deck& deck, double t);

/// The end forces at time t from the fluid model: forward closure p A_F, nozzle
/// k_N p A_F (1 - A_T/A_F) or F_f - C_F p A_T (paper 6.7-6.8 with the sign note of DESIGN
/// section 1; thrust 6.20).
fem::EndForces end_forces(const Deck& deck, double t);

/// The internal-flow model of the deck (pressure history, nozzle, thrust model, gas).
fluid::FlowModel flow_model(const Deck& deck);

/// The prestress model of the deck at time t (chamber pressure, flow area, tension model).
dyn::PrestressModel prestress_model(const Deck& deck, double t);

/// The deck's mass-matrix scheme.
fem::MassScheme mass_scheme(const Deck& deck);

/// How the axial force enters the deck's lateral equation (model.axial_force,
/// model.pressure_tension).
dyn::LateralForceModel lateral_force_model(const Deck& deck);

}  // namespace vmbeam::app
