#include "apps/deck_modes.h"

#include <algorithm>
#include <string>

#include "apps/input_error.h"
#include "apps/model_builder.h"

namespace vmbeam::app {

dyn::FrozenModes deck_frozen_modes(const Deck& deck, const fem::Body& body, double t, int count) {
  try {
    return dyn::frozen_modes(body, mass_scheme(deck), deck.mesh.quadrature_points, t, end_forces(deck, t),
                             prestress_model(deck, t), count);
  } catch (const fem::ModalAccuracyError& e) {
    // Double precision cannot resolve the frequencies of this mesh (or a mode failed its
    // check): the element count is the key to change.
    const auto k = static_cast<std::size_t>(std::clamp(e.segment(), 0, static_cast<int>(deck.segments.size()) - 1));
    throw InputError(deck.elements_key(k), std::to_string(deck.segments[k].elements),
                     std::string(e.what()) + "; use fewer elements");
  }
}

}  // namespace vmbeam::app
