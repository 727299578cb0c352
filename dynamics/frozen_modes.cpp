#include "dynamics/frozen_modes.h"

namespace vmbeam::dyn {

void lateral_prestress(const fem::StructuralMatrices& sm, double t, const fem::EndForces& ends,
                       const PrestressModel& prestress, std::vector<double>& P_q) {
  P_q.resize(sm.quadrature_x().size());
  fem::quasi_static_axial_force(sm.body(), t, ends, sm.quadrature_x(), P_q);
  if (prestress.effective_tension) {
    for (double& P : P_q) P -= prestress.pressure * prestress.flow_area;
  }
}

FrozenModes frozen_modes(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
                         double t, const fem::EndForces& ends, const PrestressModel& prestress,
                         int count) {
  FrozenModes out;
  out.time = t;
  // Each field in the square-root form of fem::solve_modes: K and K_G are never assembled
  // for the eigensolver (docs/modal_accuracy.md).
  fem::StructuralMatrices axial(body, fem::Field::axial, scheme, quadrature_points);
  fem::SparseMatrix Ma = axial.assembler().zero_matrix();
  axial.fill_mass(t, Ma);
  fem::StructuralMatrices lateral(body, fem::Field::lateral, scheme, quadrature_points);
  fem::SparseMatrix Ml = lateral.assembler().zero_matrix();
  lateral.fill_mass(t, Ml);
  std::vector<double> P_q;
  lateral_prestress(lateral, t, ends, prestress, P_q);

  // A mesh too fine for double precision is refused before any field is solved.
  fem::ModalOptions opt;
  opt.count = count;
  const double a_axial = fem::check_modal_accuracy(axial, Ma, t, {}, opt);
  const double a_unstressed = fem::check_modal_accuracy(lateral, Ml, t, {}, opt);
  const double a_lateral = fem::check_modal_accuracy(lateral, Ml, t, P_q, opt);
  opt.a_priori = false;

  out.axial = fem::solve_modes(axial, Ma, t, {}, opt);
  out.axial.accuracy_estimate = a_axial;
  out.lateral_unstressed = fem::solve_modes(lateral, Ml, t, {}, opt);
  out.lateral_unstressed.accuracy_estimate = a_unstressed;
  out.lateral = fem::solve_modes(lateral, Ml, t, P_q, opt);
  out.lateral.accuracy_estimate = a_lateral;
  return out;
}

}  // namespace vmbeam::dyn
