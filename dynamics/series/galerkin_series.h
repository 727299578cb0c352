// Galerkin series of a burning body with a non-uniform grain on the free-free modes of its uniform case.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "dynamics/series/axial_modes.h"
#include "dynamics/series/dormand_prince.h"
#include "dynamics/series/lateral_modes.h"
#include "numerics/end_forces.h"

namespace vmbeam::series {

/// The body of the Galerkin series: one uniform case section (EA, EI constant) of length L
/// on x in [-L/2, L/2] (nozzle at -L/2), carrying any mass per length m(x, t) (case and
/// propellant, docs/series.md Sec. 11), loaded by end forces that may vary in time.
struct GalerkinProblem {
  double L = 0.0;   ///< length
  double EA = 0.0;  ///< axial stiffness of the case
  double EI = 0.0;  ///< bending stiffness of the case (needed with lateral terms)
  /// m(x, t) > 0 per unit length, the only input that varies along x.
  std::function<double(double x, double t)> mass;
  /// Body coordinates inside (-L/2, L/2) where m or its slope may jump (segment
  /// junctions): the quadrature panels end there, so the modal integrals stay exact to the
  /// rule's degree on each smooth piece.
  std::vector<double> breakpoints;
  /// Body coordinates inside (-L/2, L/2) where m(., t) is not smooth at time t, moving ones
  /// included (a burning front, a point burning out, a port face or wall crossing); `out`
  /// arrives empty. Empty function: none besides `breakpoints`. At every evaluation time the
  /// panel holding such a point is replaced by a Gauss rule on each side of it, so that the
  /// modal integrals stay exact to the rule's degree and continuous in t (docs/moving_mass.md
  /// Sec. 6). Points on a fixed panel end change nothing.
  std::function<void(double t, std::vector<double>& out)> breakpoints_at;
  /// Times in (0, t_end] where m(x, t) or the end forces are not smooth in t (burnout
  /// instants, the rows of an interpolated burn or pressure): advance_to() stops the
  /// Dormand-Prince march there and restarts it, so that no step straddles a kink.
  std::vector<double> events;
  /// F_f(t) (+x at +L/2) and F_a(t) (-x at -L/2); the lateral gimbal force must be zero.
  std::function<numerics::EndForces(double t)> ends;
  double gravity_axial = 0.0;  ///< g sin(theta) in the rigid flight (5.8); the elastic loads do not see it (5.9)
  int n_axial = 20;            ///< elastic axial modes phi_1..phi_N (5.13); the rigid translation is added
  int n_lateral = 2;           ///< elastic lateral modes psi_1..psi_N (5.28)
  /// Include the lateral rigid translation and rotation in the basis (the element model
  /// has them: under axis-fixed end loads the rotation has the stiffness int P dx and
  /// couples to bending, README "Physics notes"); false is the paper's elastic basis.
  bool lateral_rigid_modes = true;
  double rtol = 1e-10;  ///< relative tolerance of the Dormand-Prince integration
  double t_end = 0.0;   ///< end of the interval; the load scale is sampled over [0, t_end]
};

/// Initial modal coordinates in the Galerkin basis (empty: zero): axial q, q' of size
/// n_axial + 1 (the rigid translation first), lateral eta, eta' of size n_lateral (+ 2
/// with the rigid modes, translation and rotation first).
struct GalerkinInitial {
  Eigen::VectorXd q, q_t, eta, eta_t;
};

/// Galerkin solution on the exact free-free modes of the uniform case (bar modes of
/// AxialModes, beam modes of FreeFreeBeamModes, normalized with the mean initial mass
/// m_ref): the modal mass matrices M_ij(t) = int m(x, t) phi_i phi_j dx are full for a
/// non-uniform grain, so the modal equations couple through them,
///   M_a(t) q'' + K_a q = U(t),         K_a = diag(0, w_i^2),       (5.17 generalized)
///   M_y(t) eta'' + (K_EI + K_G(t)) eta = 0,   K_G,rs = int P psi_r' psi_s' dx,  (5.31)
/// with U_i = F_f phi_i(L/2) - F_a phi_i(-L/2) - (T/M) int m phi_i (the relief of 5.9).
/// The rigid translation in the axial basis keeps the frame of the element model
/// (int m u'' = 0). Output fields are elastic (mean axes, int m u = 0, int m y =
/// int m x y = 0); u and P are the closed-form quasi-static part plus the modal remainder
/// q_i - U_i / w_i^2 (the mode-acceleration form of docs/series.md Sec. 3). Integrated by
/// DormandPrince to the problem's rtol, stopping and restarting at the problem's events;
/// advance_to() marches forward only. Breakpoints that move split the quadrature panels at
/// each evaluation time (docs/moving_mass.md Sec. 6): no term from dm/dt enters, since the
/// burned mass leaves with the case's velocity (4.2) and the inertia is m u''.
class GalerkinSeries {
 public:
  explicit GalerkinSeries(GalerkinProblem problem, const GalerkinInitial& initial = {});

  /// Integrates to t (time() <= t <= t_end); the field evaluators then refer to t.
  void advance_to(double t);
  /// The current time.
  double time() const { return dp_->time(); }

  /// Elastic axial displacement from the mean axes at x.
  double u(double x) const;
  /// Axial force P = EA u_x at x: P_s + EA sum phi_i' (q_i - U_i / w_i^2).
  double P(double x) const;
  /// u(L/2) - u(-L/2).
  double elongation() const;
  /// Elastic lateral deflection from the mean axes at x.
  double y(double x) const;

  /// Rigid displacement, velocity and acceleration of the mean axes along the flight path
  /// (docs/moving_mass.md): the frame's X of M X'' = T - M g sin theta (5.8) plus the mean
  /// of the frame displacement, (1/M) int m u dx, and of its velocity.
  double X() const;
  /// The rigid velocity (frame velocity plus (1/M) int m u_t dx).
  double Xdot() const;
  /// T / M - g sin theta.
  double Xddot() const;

  /// M(t) = int m dx at the current time.
  double mass() const { return mass_total_; }
  /// S(t) / M(t), the centre of mass of the undeformed body.
  double centre_of_mass() const { return first_moment_ / mass_total_; }
  /// The thrust T = F_f - F_a at the current time.
  double thrust() const { return ends_.thrust(); }
  /// int P_s / EA dx at time t: the static elongation under the loads at t.
  double static_elongation(double t) const;

  /// The modal mass matrices at time t (tests and diagnostics).
  Eigen::MatrixXd axial_mass(double t) const;
  /// The axial modal load U(t) (the rigid entry U_0 = 0), tests and diagnostics.
  Eigen::VectorXd axial_load(double t) const;
  /// The quasi-static axial force P_s(x, t) = F_a + (T/M) int_{-L/2}^x m (docs/series.md Sec. 11).
  double static_force(double x, double t) const;
  /// The events the march stops at (sorted, inside (0, t_end]).
  const std::vector<double>& events() const { return events_; }
  /// M_y(t), rigid modes first when included.
  Eigen::MatrixXd lateral_mass(double t) const;
  /// The axial and lateral coordinates at the current time (Galerkin basis).
  Eigen::VectorXd q() const { return dp_->state().segment(0, na_); }
  /// Lateral coordinates (zero when the lateral field is at rest: it then stays at rest).
  Eigen::VectorXd eta() const;
  /// The bar and beam modes of the case.
  const AxialModes& axial_modes() const { return axial_; }
  /// Elastic lateral modes (empty when n_lateral = 0).
  const FreeFreeBeamModes& lateral_modes() const { return beam_; }
  /// The mode-k (1-based) shape of the unstressed lateral problem at t = 0 in this basis,
  /// scaled so that its largest |y| is `amplitude` and y(+L/2) >= 0: the Galerkin
  /// counterpart of the element model's initial.lateral_mode.
  Eigen::VectorXd lateral_mode_shape(int k, double amplitude) const;
  /// The problem.
  const GalerkinProblem& problem() const { return p_; }
  /// Counters of the integration.
  const AdaptiveStats& stats() const { return dp_->stats(); }

 private:
  /// Composite 12-point Gauss rule on panels that end at the breakpoints.
  struct Quadrature {
    std::vector<double> a, b;  // panel ends
    Eigen::VectorXd x, w;      // nodes and weights, panel by panel
  };
  /// A panel of the rule at one time: its ends, the first of its kRule rows in the node
  /// arrays, and the moments int m, int x m from -L/2 to its start.
  struct Panel {
    double a, b;
    Eigen::Index row;
    double c0, c1;
  };
  static Quadrature make_quadrature(const GalerkinProblem& p);
  // int_{-L/2}^{L/2} m(x, t) f(x) dx on the fixed panels split at breakpoints_at(t) (the
  // slow path of construction and diagnostics: m and f evaluated at every node).
  template <class F>
  static double integrate(const GalerkinProblem& p, const Quadrature& quad, double t, F&& f, double upto);
  static double mean_mass(const GalerkinProblem& p, const Quadrature& quad);
  // The rule at time t (layout_): the fixed panels, those holding a breakpoint of
  // breakpoints_at(t) replaced by sub-panels in the extra rows (their own rows weighted 0).
  void set_layout(double t) const;
  // Basis values and slopes at row r from x.
  void fill_basis_row(Eigen::Index r, double x) const;
  void reserve_extra(int panels) const;
  // m at the nodes at time t into m_q_ and w m into wm_; returns M(t).
  double sample_mass(double t) const;
  // M_a(t) from wm_ (lower triangle) and U(t) from wm_ and the end forces.
  void axial_matrices(const numerics::EndForces& ends, double a_rel) const;
  void lateral_mass_matrix() const;
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const;
  // int m and int x m from -L/2 to every node and panel start of layout_, from m_q_.
  void cumulative() const;
  // int_{-L/2}^x m and int_{-L/2}^x s m(s) ds at the current time.
  std::pair<double, double> moments_to(double x) const;
  double static_displacement(double x) const;  // u_s(x) with u_s(-L/2) = 0
  void refresh();

  GalerkinProblem p_;
  Quadrature quad_;
  double m_ref_;
  AxialModes axial_;
  FreeFreeBeamModes beam_;
  int na_ = 0, nl_ = 0;  // axial and lateral basis sizes
  int nr_ = 0;           // lateral rigid modes in the basis (0 or 2)
  bool lateral_active_ = false;
  double g_ = 0.0;

  // Node arrays: the fixed panels' rows, then extra rows for the sub-panels of split panels.
  // Mutable: set_layout() refills the weights and the extra rows at each evaluation time.
  mutable Eigen::VectorXd X_, W_;          // nodes and weights at the layout's time
  mutable Eigen::MatrixXd Phi_, dPhi_;     // phi_j(x_q), j = 0..N; phi_j'(x_q), j = 1..N
  mutable Eigen::MatrixXd Psi_, dPsi_;     // lateral basis values and slopes at the nodes
  Eigen::Index nq_ = 0;                    // rows of the fixed panels
  mutable std::vector<Panel> layout_;      // the panels at layout_t_, in x order
  mutable std::vector<Panel> now_;         // the panels at time() (moments_to)
  mutable double layout_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable std::vector<double> cuts_;       // scratch of breakpoints_at
  mutable std::vector<std::size_t> split_; // fixed panels split at layout_t_
  std::vector<double> events_;
  Eigen::MatrixXd Aint_;         // integration matrix of the 12-point rule on [-1, 1]
  Eigen::VectorXd w2_, Omega2_;  // diagonals of K_a and K_EI
  Eigen::VectorXd phi_fwd_, phi_aft_;

  // Scratch of the right-hand side, sized once.
  mutable Eigen::VectorXd m_q_, wm_, sqrt_wm_, C0_, C1_, Pq_, U_, rhs_a_, rhs_l_, qd_;
  mutable Eigen::MatrixXd Ma_, My_, KG_, tmp_a_, tmp_l_;
  mutable Eigen::LDLT<Eigen::MatrixXd> ldlt_a_, ldlt_l_;

  std::optional<DormandPrince> dp_;

  // The current time's derived quantities (refresh()).
  numerics::EndForces ends_;
  double mass_total_ = 0.0, first_moment_ = 0.0, a_rel_ = 0.0;
  double u_mean_ = 0.0, frame_mean_u_ = 0.0, frame_mean_v_ = 0.0;
  double y_rigid_a_ = 0.0, y_rigid_b_ = 0.0;  // the lateral rigid part a + b x removed
  Eigen::VectorXd qd_now_, eta_now_;
};

}  // namespace vmbeam::series
