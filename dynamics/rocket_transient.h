// The FE transient of the burning rocket: axial, then lateral, then rigid flight each step.
#pragma once

#include <concepts>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/integrator.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/output_clock.h"
#include "dynamics/planar_flight.h"
#include "dynamics/rigid_flight.h"

namespace vmbeam::dyn {

/// The time step as a function of time: a constant dt, or a schedule of steps that hold
/// from each listed time on (piecewise constant, times ascending from 0). Single-step
/// schemes take any step sequence; a change is best kept gradual with HHT and
/// generalized-alpha, whose algorithmic acceleration lags by (alpha_m - alpha_f) dt
/// (docs/integrators.md).
struct StepSchedule {
  double dt = 0.0;
  std::vector<double> times, values;
  /// The step to take from time t (dt when no schedule is given).
  double at(double t) const;
  bool given() const { return dt > 0.0 || !values.empty(); }
};

/// The rigid flight the elastic fields ride on (docs/planar.md).
enum class FlightModel {
  straight,  ///< X along a straight path at the constant angle theta0 (paper 5.8)
  planar,    ///< X, Y and the attitude theta as unknowns (paper 3.34-3.36, docs/planar.md)
};

struct TransientOptions {
  Method method = Method::newmark;
  IntegratorParameters parameters;
  StepSchedule step;      ///< fixed or scheduled step; none: the explicit stable step
  double t_end = 0.0;
  int output_every = 1;   ///< observe every k-th step (and the last)
  std::vector<double> shape_times;
  double gravity = 0.0;
  double theta0 = 1.5707963267948966;  ///< flight-path angle (vertical)
  FlightModel flight = FlightModel::straight;
  double theta0_deg = 90.0;      ///< planar: the initial flight-path angle in degrees
  double theta_rate0 = 0.0;      ///< planar: initial attitude rate theta'(0)
  double lateral_velocity0 = 0.0;  ///< planar: initial Ydot across the initial path
  LateralForceModel lateral;
  bool mass_rate_term = false;
  /// A run stops when the energy exceeds this multiple of the largest of the initial
  /// energy and the work scale of the end forces (a diverging solution, not physics).
  double divergence_factor = 1e8;
};

/// Everything an observer may read at an output time. Elastic fields are measured from
/// the mean axes (rigid motion removed in the M(t) inner product).
struct TransientView {
  double t = 0.0;
  long step = 0;
  bool shape = false;  ///< this output time is one of the requested shape times
  /// The rigid motion of the mean axes (docs/moving_mass.md): X = (1/M) int m w dx, Xdot =
  /// (1/M) int m w_t dx, the m-weighted means of the absolute axial displacement and velocity
  /// of the material present at t, and Xddot = T/M - g sin theta (5.8). A case point x moves
  /// by X + u(x); for a uniform burn of a body without case or point masses X is the rigid
  /// solution of (5.8) itself.
  const RigidState* rigid = nullptr;
  /// The centre of mass measured from the case's geometric centre (x = 0) in the deformed
  /// body: S/M - u(0) (the mean-axis condition int m u = 0 puts the elastic part of the
  /// centre of mass at the mean axes' origin, docs/moving_mass.md Sec. 4).
  double x_cm = 0.0;
  const LoadState* loads = nullptr;
  double mass_total = 0.0;
  const AxialSystem* axial = nullptr;
  const LateralSystem* lateral = nullptr;
  const Eigen::VectorXd* u = nullptr;  ///< elastic axial displacement per node
  const Eigen::VectorXd* y = nullptr;  ///< elastic lateral dofs (y, theta per node)
  const std::vector<double>* P = nullptr;  ///< axial force EA u_x per element
  double energy = 0.0;  ///< strain + kinetic energy of both fields in body axes
  /// The axial and lateral solutions before their rigid modes are taken out: displacements
  /// from the case's undeformed position in the frame that moves with rigid_case->X (the
  /// integrators' frame; for a non-uniform burn it drifts from the mean axes' X by
  /// c = (1/M) int m u_case, docs/moving_mass.md Sec. 3) (the rigid-rotation
  /// pseudo-mode shows here, not in u and y).
  const Eigen::VectorXd* u_case = nullptr;
  const Eigen::VectorXd* y_case = nullptr;
  /// The rigid motion of that frame, M X'' = T - M g sin theta (5.8): X + u(x) and
  /// rigid_case->X + u_case(x) are the same absolute displacement of the case point x.
  const RigidState* rigid_case = nullptr;
  /// The planar model's rigid state (null in the straight model): X, Y in the path axes of
  /// the initial flight path, phi = theta - theta0 (docs/planar.md).
  const PlanarState* planar = nullptr;
  double theta0 = 0.0;  ///< the initial flight-path angle (rad), for theta = theta0 + phi
};

/// A diverging solution (NaN or an energy blow-up): the run stops with this message.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The run stopped because its caller asked it to (TransientObserver::stop_requested).
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the transient reports to its caller and asks of it. `output` is called at every
/// output time (numerical code never prints, observers do). `stop_requested`, when set, is
/// asked before every step, not only at output times, so a request (an interrupt) is
/// honoured within one step whatever output.every is; a true answer ends the run with
/// StopRequested.
struct TransientObserver {
  using Output = std::function<void(const TransientView&)>;
  using StopRequest = std::function<bool()>;

  /// An observer of the output times only.
  template <class F>
    requires std::invocable<F&, const TransientView&>
  TransientObserver(F&& f) : output(std::forward<F>(f)) {}  // implicit, as std::function was
  /// An observer that may also ask the run to stop.
  TransientObserver(Output out, StopRequest stop) : output(std::move(out)), stop_requested(std::move(stop)) {}

  Output output;
  StopRequest stop_requested;
};

/// Counters of one run.
struct TransientStats {
  long steps = 0;
  SolverStats axial_solver, lateral_solver;
  double dt_min = 0.0, dt_max = 0.0;
};

/// Runs the transient from the initial state to t_end (paper initial conditions 6.1 with an
/// optional initial lateral shape). Staggered and exact for this one-way coupling: the
/// axial equation does not contain y (paper 5.9), so the axial step is taken first and the
/// lateral step then sees P = EA u_x at the new time (5.10-5.11).
TransientStats run_transient(AxialSystem& axial, LateralSystem& lateral,
                             const Eigen::VectorXd& y0, const TransientOptions& options,
                             const TransientObserver& observer);

}  // namespace vmbeam::dyn
