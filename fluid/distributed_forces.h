// Distributed loads of the moving gas on the case, as coefficients per unit length.
#pragma once

#include "fluid/chamber_flow.h"

namespace vmbeam::fluid {

// Convention for the lateral equation in body axes (paper 5.10 with the fluid terms moved
// to the left where they multiply the unknown):
//   m y_tt + c_yxt y_xt + (EI y'')'' - ((P + dP) y')' = f_y,  f_y includes c_theta theta'
// with P = EA u' the wall tension, dP the tension corrections below (to be added to P in
// the geometric stiffness K_G(P)), c_yxt the coefficient of the gyroscopic term and
// c_theta the jet-damping coefficient. v_x is the signed axial gas velocity (< 0: the gas
// runs to the nozzle at -x); m_F = rho A_F.

/// Lateral Coriolis force per unit length on the case, -2 theta' m_F v_x (3.4, 3.28);
/// opposes the rotation about the centre of mass (jet damping).
double coriolis_lateral_force(double theta_dot, double m_F, double v_x);

/// c_theta = -2 m_F v_x = 2 Mdot(x), the force per length per unit theta' (3.4).
double jet_damping_coefficient(const FlowState& s);

/// Pipe-conveying-fluid centrifugal term: dP = -m_F v^2, the flow acting as a compression
/// on the curved tube (Paidoussis, Fluid-Structure Interactions vol. 1, 1998, eq. 3.38:
/// + m_F U^2 y'' on the left). Beyond the paper; off by default.
double pipe_flow_centrifugal_tension(double m_F, double v);
/// The centrifugal tension correction at a section.
double pipe_flow_centrifugal_tension(const FlowState& s);

/// Pipe-conveying-fluid Coriolis term: c_yxt = 2 m_F v_x, coefficient of y_xt (Paidoussis
/// 1998, eq. 3.38: + 2 m_F U y_xt); the elastic counterpart of the rigid-body jet damping.
/// Beyond the paper; off by default.
double pipe_flow_coriolis_damping(double m_F, double v_x);
/// The gyroscopic coefficient at a section.
double pipe_flow_coriolis_damping(const FlowState& s);
/// The same from the mass flow Mdot(x) toward the nozzle alone: 2 m_F v_x = -2 Mdot(x)
/// (4.1, 4.4), finite where the gas has no density yet (docs/flow_terms.md Sec. 2).
double coriolis_slope_rate_coefficient(double mass_flow);

/// Effective-tension correction of a pressurised tube: dP = -p A_F, the resultant of the
/// internal pressure on the curved wall (Paidoussis 1998, eqs. 4.13-4.17; Palmer & Baldry,
/// JPT 1974). With it the closures' p A_F wall tension no longer stiffens bending.
/// Beyond the paper; off by default.
double pressure_effective_tension(double p, double flow_area);

/// Which beyond-the-paper terms to include; the defaults are the paper's model.
struct DistributedFlowOptions {
  /// The centrifugal m_F v^2 term in the lateral field's K_G (and, in the section
  /// coefficients below, also the 2 m_F v y_xt coefficient, as before).
  bool pipe_flow = false;
  bool pressure_effective_tension = false;  ///< -p A_F
  /// The Coriolis term 2 m_F v y_xt with its jet damping in the lateral field's C
  /// (docs/flow_terms.md). The deck turns it on with model.gas_coriolis or model.pipe_flow.
  bool coriolis = false;
};

/// All coefficients at one section, for the FE side to integrate at quadrature points.
struct DistributedFlowCoefficients {
  double jet_damping = 0.0;      ///< c_theta: f_y = c_theta theta' (always on: the paper's)
  double slope_rate_damping = 0.0;  ///< c_yxt, coefficient of y_xt on the left
  double tension = 0.0;          ///< dP added to P in K_G(P)
};

/// The coefficients at a section for the chosen options.
DistributedFlowCoefficients distributed_coefficients(const FlowState& s,
                                                     const DistributedFlowOptions& options = {});

}  // namespace vmbeam::fluid
