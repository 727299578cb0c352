#include "dynamics/lateral_system.h"

#include <algorithm>
#include <stdexcept>

#include "fluid/distributed_forces.h"
#include "fluid/gas.h"
#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::dyn {

LateralSystem::LateralSystem(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
                             const RocketLoads& loads, LateralForceModel model, bool mass_rate_term,
                             std::shared_ptr<fem::LineMassSampler> line_mass)
    : FieldSystem(body, fem::Field::lateral, scheme, quadrature_points, mass_rate_term, std::move(line_mass)),
      loads_(loads),
      model_(model),
      quasi_static_(body, sm_.quadrature_x()),
      P_q_(sm_.quadrature_x().size(), 0.0),
      P_e_(body.mesh().element_count(), 0.0),
      f_ext_(Eigen::VectorXd::Zero(size())),
      pipe_flow_(loads.flow().distributed.pipe_flow),
      Mdot_q_(pipe_flow_ ? sm_.quadrature_x().size() : 0, 0.0),
      coriolis_(loads.flow().distributed.coriolis),
      coriolis_q_(coriolis_ ? sm_.quadrature_x().size() : 0, 0.0) {
  if (coriolis_) slope_rate_.emplace(sm_);
  if (model_.follower_end_loads) follower_.emplace(body.mesh(), sm_.assembler(), K_);
}

void LateralSystem::couple(const AxialSystem& axial, const Eigen::VectorXd& u_axial) {
  axial_ = &axial;
  u_axial_ = &u_axial;
}

void LateralSystem::update(double t) {
  update_mass(t);
  const LoadState load = loads_.at(t);
  const int nq = sm_.quadrature_points();
  const double pressure_tension = model_.effective_tension ? load.pressure() * load.flow_area : 0.0;
  if (model_.dynamic) {
    if (!axial_) throw std::logic_error("lateral system: dynamic axial force needs couple()");
    // P = EA u_x is constant in each linear bar element: K_G from unit-force tables.
    axial_->element_forces(*u_axial_, P_e_);
    for (std::size_t e = 0; e < P_e_.size(); ++e) {
      P_e_[e] -= pressure_tension;
      for (int q = 0; q < nq; ++q) P_q_[e * nq + q] = P_e_[e];
    }
  } else {
    quasi_static_.evaluate(t, load.ends, P_q_);
    for (double& P : P_q_) P -= pressure_tension;
  }
  if (pipe_flow_) {
    // Pipe conveying fluid (Paidoussis 1998, eq. 3.38): the flow's centrifugal term
    // m_F v^2 y_xx acts as a compression m_F v^2 = Mdot^2 / (rho A_F) (fluid/distributed_forces.h).
    quasi_static_.mass_flow(t, Mdot_q_);
    const double m_F = fluid::density(loads_.flow().gas, load.pressure()) * load.flow_area;
    for (std::size_t i = 0; i < P_q_.size(); ++i) {
      // Where no gas moves the term is zero whatever the density (after burnout, at the
      // closed end); gas moving through a chamber without density (p = 0 during an ignition
      // ramp or a tail-off while the grain still burns) has no finite m_F v^2.
      if (Mdot_q_[i] == 0.0) continue;
      if (!(m_F > 0.0)) {
        throw numerics::ParameterError(
            "chamber_pressure", load.pressure(),
            "gas flows at t = " + numerics::number_text(t) +
                " but has no density (rho = p / (R T), paper 4.5), so the centrifugal"
                " compression Mdot^2 / (rho A_F) of {0} is unbounded",
            std::nullopt, {{"pipe_flow", "true"}});
      }
      P_q_[i] += fluid::pipe_flow_centrifugal_tension(m_F, Mdot_q_[i] / m_F);
    }
  }
  if (model_.dynamic && !pipe_flow_) {
    sm_.stiffness_plus_geometric_per_element(P_e_, K_);  // K = K_EI + K_G in one pass
  } else {
    const SparseMatrix& K0 = sm_.stiffness();
    std::copy(K0.valuePtr(), K0.valuePtr() + K0.nonZeros(), K_.valuePtr());
    sm_.add_geometric(P_q_, K_);  // the same from P at the Gauss points, one pass
  }

  if (follower_) add_follower_stiffness(load, pressure_tension);
  if (coriolis_) add_flow_damping(t);

  f_ext_[0] = load.ends.lateral;  // y at the nozzle end (node 0, dof 0)
  set_relieved_force(f_ext_);
}

void LateralSystem::add_flow_damping(double t) {
  // C_F = int 2 m_F v N N'^T dx with 2 m_F v = -2 Mdot(x) (docs/flow_terms.md Sec. 2-3): the
  // gas's Coriolis force in the bending bore, Paidoussis 1998 eq. 3.38 with the paper's
  // Mdot(x) of 4.1 (what burns forward of x flows aft through x).
  // With model.pipe_flow the centrifugal term has just evaluated the same mass flow at the
  // same points: take it rather than integrate the grain again.
  if (pipe_flow_) {
    std::copy(Mdot_q_.begin(), Mdot_q_.end(), coriolis_q_.begin());
  } else {
    quasi_static_.mass_flow(t, coriolis_q_);
  }
  for (double& c : coriolis_q_) c = fluid::coriolis_slope_rate_coefficient(c);
  // Without the mass-rate term nothing else writes C: start from zero.
  if (!FieldSystem::has_damping()) fem::Assembler::clear(C_);
  slope_rate_->add(coriolis_q_, C_);
}

void LateralSystem::add_follower_stiffness(const LoadState& load, double pressure_tension) {
  // The end values of the axial force the lateral equation sees: the end forces, less p A_F
  // under the effective tension (docs/flow_terms.md Sec. 5).
  follower_->add(load.ends.nozzle - pressure_tension, load.ends.forward - pressure_tension, K_);
}

}  // namespace vmbeam::dyn
