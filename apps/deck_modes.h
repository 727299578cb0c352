// The frozen-time modes of a deck's body, with the accuracy refusal named by its deck key.
#pragma once

#include "apps/deck.h"
#include "dynamics/frozen_modes.h"
#include "fem/body.h"

namespace vmbeam::app {

/// dyn::frozen_modes at time t with `count` flexible modes per field, on the deck's mass
/// scheme, quadrature, end forces and prestress model. A mesh whose frequencies double
/// precision cannot resolve to the modal accuracy limit (fem::ModalAccuracyError) is an
/// InputError naming the element count of the segment to coarsen. With
/// model.end_loads = "follower" the prestressed lateral spectrum is that of
/// K_EI + K_G + K_F (fem::FollowerEndLoads), non-symmetric, by fem::solve_modes_general.
dyn::FrozenModes deck_frozen_modes(const Deck& deck, const fem::Body& body, double t, int count);

/// The rigid rotation about the centre of mass, r = (y = x - x_cm, theta = 1), under the
/// prestress: its Rayleigh quotient w^2 = r^T K r / r^T M r in the rigid subspace, for each
/// end-load model (docs/flow_terms.md Sec. 6). Axis-fixed: r^T K_G r = int P dx over the
/// rotational inertia; follower: int P dx - [P (x - x_cm)] = -int P' (x - x_cm) dx = 0.
struct RigidRotation {
  double inertia = 0.0;           ///< r^T M r = int m (x - x_cm)^2 dx + point inertias
  double integral_P = 0.0;        ///< r^T K_G r = int P dx
  double end_moment = 0.0;        ///< -r^T K_F r = [P (x - x_cm)]_{-L/2}^{+L/2}
  double axis_fixed_omega2 = 0.0; ///< int P dx / inertia
  double follower_omega2 = 0.0;   ///< (int P dx - end_moment) / inertia
};
RigidRotation rigid_rotation(const Deck& deck, const fem::Body& body, double t);

}  // namespace vmbeam::app
