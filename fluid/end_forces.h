// Axial loads of the chamber gas on the case ends: closure, nozzle, thrust, gimbal side force.
#pragma once

#include <variant>

#include "numerics/end_forces.h"

namespace vmbeam::fluid {

/// Flow (bore) area A_F of the chamber and nozzle throat area A_T, 0 < A_T <= A_F.
struct NozzleGeometry {
  double flow_area = 0.0;
  double throat_area = 0.0;
};

/// Throws numerics::ParameterError naming flow_area or throat_area (e.g. a throat larger than
/// the flow area: the nozzle must converge to its throat).
void validate(const NozzleGeometry& nozzle);

/// The paper's nozzle model (4.16)-(4.17), (6.8): F_a = k_N p A_F (1 - A_T / A_F).
struct NozzleCoefficient {
  double k_N = 0.236;  ///< the paper's value; nozzle_coefficient_from_sonic_ratio gives it
};

/// A thrust-coefficient model, T = C_F p A_T; the nozzle-end force is then F_f - T.
struct ThrustCoefficient {
  double C_F = 0.0;
};

/// How the nozzle end is loaded.
using ThrustModel = std::variant<NozzleCoefficient, ThrustCoefficient>;

/// Throws numerics::ParameterError naming nozzle_coefficient (k_N in [0, 1]) or
/// thrust_coefficient (C_F > 0).
void validate(const ThrustModel& model);

/// k_N = (1 - p*/p) / 2 from the linear pressure drop of (4.16) to the sonic throat,
/// p*/p = (2 / (gamma + 1))^(gamma / (gamma - 1)); 0.2359 for gamma = 1.4 (docs/fluid.md).
double nozzle_coefficient_from_sonic_ratio(double gamma);

/// Forward closure force F_f = p A_F, acting +x on the case at x = +L/2 (4.17, 6.7).
double forward_closure_force(double p, double flow_area);

/// Nozzle force F_a = k_N p A_F (1 - A_T / A_F), acting -x on the case at x = -L/2
/// (4.17, 6.8; the sign is the self-consistent one of DESIGN.md Sec. 1).
double nozzle_force(double p, const NozzleGeometry& nozzle, double k_N);

/// Thrust T = C_F p A_T of a thrust-coefficient model.
double thrust_from_coefficient(double p, double throat_area, double C_F);

/// What turns with the gimballed nozzle.
enum class GimbalModel {
  jet_momentum,   ///< only the chamber jet's momentum flux m_F v^2 at x = -L/2 (3.26)-(3.28)
  thrust_vector,  ///< the whole exhaust, so the thrust T turns (docs/fluid.md)
};

/// Gimbal angle gamma of the nozzle (rad, |gamma| < pi/2; gamma > 0 turns the exhaust
/// toward -y, so the side force on the body is +y, as in 3.26-3.28).
struct Gimbal {
  double angle = 0.0;
  GimbalModel model = GimbalModel::jet_momentum;
};

/// Throws numerics::ParameterError naming gimbal_angle if it is not finite or |gamma| >= pi/2.
void validate(const Gimbal& gimbal);

/// Change of the force at x = -L/2 from turning a force F through gamma: axial = -F (1 -
/// cos gamma) (+x positive), lateral = F sin gamma (+y positive). With F = m_F v^2(-L/2)
/// this is (3.27)-(3.28); with F = T, the whole thrust vector turns.
struct GimbalForce {
  double axial = 0.0;
  double lateral = 0.0;
};
/// The gimbal force for the turned force F (m_F v^2 or T) and angle gamma.
GimbalForce gimbal_force(double turned_force, double angle);

/// Forces of the gas on the case ends at one time (p, F_f, F_a, the side force; thrust()).
using numerics::EndForces;

/// End forces for pressure p. jet_momentum_flux = m_F v^2 at the nozzle entrance
/// (= Mdot^2 / (rho A_F)) is used only by GimbalModel::jet_momentum with gamma != 0.
/// closure_area is the bore's area at the forward closure when it differs from the nozzle
/// entrance's nozzle.flow_area (a port grain, docs/grains.md Sec. 4); 0 means the same.
EndForces end_forces(double p, const NozzleGeometry& nozzle, const ThrustModel& model,
                     const Gimbal& gimbal = {}, double jet_momentum_flux = 0.0,
                     double closure_area = 0.0);

}  // namespace vmbeam::fluid
