// The lateral field of the burning rocket: bending prestressed by the axial force (5.10-5.11).
#pragma once

#include <optional>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/field_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/follower_load.h"
#include "fem/gyroscopic_matrix.h"
#include "fem/quasi_static_force.h"

namespace vmbeam::dyn {

/// Which axial force stiffens the bending (DESIGN section 1).
struct LateralForceModel {
  /// dynamic: P = EA u_x of the current axial solution (paper 5.11, the default);
  /// quasi-static: P_s(x, t) from the end forces and the inertial relief.
  bool dynamic = true;
  /// effective tension P - p A_F (the fluid's push on the curved wall cancels the wall
  /// tension of the closures: Paidoussis 1998 eqs. 4.13-4.17); false is the paper's model.
  bool effective_tension = false;
  /// The end forces follow the deflected end tangents (model.end_loads = "follower"): the
  /// non-symmetric load stiffness fem::FollowerEndLoads; false: axis-fixed (the paper's).
  bool follower_end_loads = false;
};

/// m(x, t) y_tt + (EI y_xx)_xx - (P y_x)_x = f_y in body axes with free-free ends
/// (3.40-3.41): K(t) = K_EI + K_G(P(t)) refilled every update; f_y is the gimbal side
/// force at the nozzle end with its inertial relief (zero in the paper's case).
/// With the gas's Coriolis term (model.pipe_flow or model.gas_coriolis) C gains
/// int 2 m_F v N N'^T dx (Paidoussis 1998 eq. 3.38; the elastic form of the jet damping
/// -2 theta' m_F v, 3.4), and with follower end loads K gains K_F at the end nodes: both are
/// non-symmetric, so the system then declares itself so and the integrators factor with LU
/// (docs/flow_terms.md).
class LateralSystem final : public FieldSystem {
 public:
  /// `line_mass`: see FieldSystem (shared with the other field by the transient set-up).
  LateralSystem(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
                const RocketLoads& loads, LateralForceModel model, bool mass_rate_term,
                std::shared_ptr<fem::LineMassSampler> line_mass = nullptr);
  /// The axial system and the displacement vector whose force the dynamic model uses;
  /// the caller keeps u_axial at the time of each update (the axial field is advanced first).
  void couple(const AxialSystem& axial, const Eigen::VectorXd& u_axial);
  void update(double t) override;
  /// The axial force at the Gauss points at the last update (what K_G was built from).
  const std::vector<double>& tension() const { return P_q_; }
  /// False while the Coriolis term or follower end loads are on (LU backends).
  bool symmetric() const override { return !(coriolis_ || follower_); }
  /// C also holds the Coriolis matrix when that term is on.
  bool has_damping() const override { return coriolis_ || FieldSystem::has_damping(); }
  /// 2 m_F v = -2 Mdot(x) at the Gauss points at the last update (empty without the term).
  const std::vector<double>& coriolis_coefficient() const { return coriolis_q_; }

 protected:
  std::span<const double> tension_at_gauss_points() const override { return P_q_; }

 private:
  const RocketLoads& loads_;
  LateralForceModel model_;
  const AxialSystem* axial_ = nullptr;
  const Eigen::VectorXd* u_axial_ = nullptr;
  fem::QuasiStaticAxialForce quasi_static_;
  std::vector<double> P_q_, P_e_;
  Eigen::VectorXd f_ext_;
  bool pipe_flow_;              // model.pipe_flow: the flow's centrifugal compression
  std::vector<double> Mdot_q_;  // gas mass flow at the Gauss points

  // The non-symmetric terms (docs/flow_terms.md): refilled on the fixed pattern.
  void add_flow_damping(double t);
  void add_follower_stiffness(const LoadState& load, double pressure_tension);
  bool coriolis_;
  std::vector<double> coriolis_q_;  // 2 m_F v at the Gauss points
  std::optional<fem::SlopeRateMatrix> slope_rate_;
  std::optional<fem::FollowerEndLoads> follower_;
};

}  // namespace vmbeam::dyn
