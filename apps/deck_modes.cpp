#include "apps/deck_modes.h"

#include <algorithm>
#include <string>

#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "fem/follower_load.h"
#include "fem/rigid_modes.h"

namespace vmbeam::app {

namespace {

// The lateral matrices of the prestressed body at t: M, K_EI + K_G(P) and K_F, the end
// forces' follower load stiffness, each on the lateral pattern.
struct LateralPencil {
  fem::StructuralMatrices sm;
  fem::SparseMatrix M, KG, K, KF;
  LateralPencil(const Deck& deck, const fem::Body& body, double t)
      : sm(body, fem::Field::lateral, mass_scheme(deck), deck.mesh.quadrature_points),
        M(sm.assembler().zero_matrix()), KG(sm.assembler().zero_matrix()), K(sm.assembler().zero_matrix()),
        KF(sm.assembler().zero_matrix()) {
    sm.fill_mass(t, M);
    const fem::EndForces ends = end_forces(deck, t);
    const dyn::PrestressModel prestress = prestress_model(deck, t);
    std::vector<double> P_q;
    dyn::lateral_prestress(sm, t, ends, prestress, P_q);
    sm.fill_geometric(P_q, KG);
    K = sm.stiffness() + KG;
    // The follower terms from the end values of the force the lateral equation sees.
    const double pA = prestress.effective_tension ? prestress.pressure * prestress.flow_area : 0.0;
    fem::FollowerEndLoads(body.mesh(), sm.assembler(), KF).add(ends.nozzle - pA, ends.forward - pA, KF);
  }
};

}  // namespace

dyn::FrozenModes deck_frozen_modes(const Deck& deck, const fem::Body& body, double t, int count) {
  try {
    dyn::FrozenModes modes = dyn::frozen_modes(body, mass_scheme(deck), deck.mesh.quadrature_points, t,
                                               end_forces(deck, t), prestress_model(deck, t), count);
    if (deck.model.end_loads == EndLoads::follower) {
      const LateralPencil p(deck, body, t);
      fem::ModalOptions opt;
      opt.count = count;
      const fem::SparseMatrix K = p.K + p.KF;
      modes.lateral = fem::solve_modes_general(K, p.M, body.mesh(), fem::Field::lateral, opt);
    }
    return modes;
  } catch (const fem::ModalAccuracyError& e) {
    // Double precision cannot resolve the frequencies of this mesh (or a mode failed its
    // check): the element count is the key to change.
    const auto k = static_cast<std::size_t>(std::clamp(e.segment(), 0, static_cast<int>(deck.segments.size()) - 1));
    throw InputError(deck.elements_key(k), std::to_string(deck.segments[k].elements),
                     std::string(e.what()) + "; use fewer elements");
  }
}

RigidRotation rigid_rotation(const Deck& deck, const fem::Body& body, double t) {
  const LateralPencil p(deck, body, t);
  const fem::RigidBasis rb = fem::rigid_basis(body.mesh(), fem::Field::lateral);
  // Columns: translation, rotation about x = 0; turn the second about the centre of mass.
  const Eigen::VectorXd tr = rb.vectors.col(0);
  Eigen::VectorXd r = rb.vectors.col(1);
  const double x_cm = tr.dot(p.M * r) / tr.dot(p.M * tr);
  r -= x_cm * tr;
  RigidRotation out;
  out.inertia = r.dot(p.M * r);
  // K_EI r = 0 (Hermite shapes reproduce a rigid motion), so r^T K r is K_G's; K_EI is left
  // out so that its round-off (of order eps ||K_EI|| ||r||^2) stays out of the quotient.
  out.integral_P = r.dot(p.KG * r);
  out.end_moment = -r.dot(p.KF * r);
  out.axis_fixed_omega2 = out.integral_P / out.inertia;
  out.follower_omega2 = (out.integral_P - out.end_moment) / out.inertia;
  return out;
}

}  // namespace vmbeam::app
