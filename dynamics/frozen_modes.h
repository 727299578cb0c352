// Frozen-time modes of the rocket: axial, lateral unstressed and lateral prestressed.
#pragma once

#include <vector>

#include "fem/body.h"
#include "fem/modal_analysis.h"
#include "fem/quasi_static_force.h"
#include "fem/structural_matrices.h"

namespace vmbeam::dyn {

/// How the axial force enters the lateral bending equation (DESIGN section 1).
struct PrestressModel {
  /// The chamber pressure p and flow area A_F; with `effective_tension` the lateral
  /// equation sees the effective tension P - p A_F (fluid pressure on the curved wall,
  /// Paidoussis 1998 eqs. 4.13-4.17), otherwise the wall force P alone (paper 5.10-5.11).
  double pressure = 0.0;
  double flow_area = 0.0;
  bool effective_tension = false;
};

/// The three spectra at one frozen time t.
struct FrozenModes {
  double time = 0.0;
  fem::ModalResult axial;
  fem::ModalResult lateral_unstressed;
  fem::ModalResult lateral;  ///< prestressed by the quasi-static axial force P_s(x, t)
};

/// Computes the first `count` flexible modes of each kind at time t, each checked by
/// fem::solve_modes (fem::ModalAccuracyError); the a-priori accuracy of all three is
/// checked before any is solved.
FrozenModes frozen_modes(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
                         double t, const fem::EndForces& ends, const PrestressModel& prestress,
                         int count);

/// The axial force the lateral equation sees at the Gauss points of `sm`: the
/// quasi-static wall force, less p A_F under the effective-tension model.
void lateral_prestress(const fem::StructuralMatrices& sm, double t, const fem::EndForces& ends,
                       const PrestressModel& prestress, std::vector<double>& P_q);

}  // namespace vmbeam::dyn
