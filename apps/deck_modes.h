// The frozen-time modes of a deck's body, with the accuracy refusal named by its deck key.
#pragma once

#include "apps/deck.h"
#include "dynamics/frozen_modes.h"
#include "fem/body.h"

namespace vmbeam::app {

/// dyn::frozen_modes at time t with `count` flexible modes per field, on the deck's mass
/// scheme, quadrature, end forces and prestress model. A mesh whose frequencies double
/// precision cannot resolve to the modal accuracy limit (fem::ModalAccuracyError) is an
/// InputError naming the element count of the segment to coarsen.
dyn::FrozenModes deck_frozen_modes(const Deck& deck, const fem::Body& body, double t, int count);

}  // namespace vmbeam::app
