// Adaptive Dormand-Prince 5(4) integration of a first-order system y' = f(t, y), for the Galerkin series.
#pragma once

#include <functional>
#include <limits>

#include <Eigen/Dense>

namespace vmbeam::series {

/// Error control of the adaptive integrator. A step is accepted when the weighted rms of
/// the local error estimate, e_i / (rtol (scale_i + max(|y_i|, |y_new_i|))), is at most 1
/// (Hairer, Norsett & Wanner, Solving ODEs I, 2nd ed. 1993, Sec. II.4, eq. 4.11). `scale`
/// sets the size below which a component counts as zero (an absolute tolerance of
/// rtol * scale_i); empty means zero (pure relative control).
struct AdaptiveOptions {
  double rtol = 1e-10;
  Eigen::VectorXd scale;
  double h_max = std::numeric_limits<double>::infinity();
  long max_steps = 50'000'000;
};

/// Steps taken, steps rejected by the error test, and right-hand-side evaluations.
struct AdaptiveStats {
  long steps = 0;
  long rejected = 0;
  long evaluations = 0;
  long restarts = 0;  ///< restart() calls (events of the right-hand side)
};

/// The embedded pair of Dormand & Prince (J. Comput. Appl. Math. 6, 1980, pp. 19-26; table
/// in Hairer et al. 1993, Table 5.2): fifth-order solution, fourth-order error estimate,
/// first-same-as-last, step size from h (1/err)^(1/5) with safety 0.9 and growth limits
/// [0.2, 5] (Hairer et al. eq. 4.13). The march only goes forward; advance_to() lands on
/// the requested time exactly, so output times need no interpolation.
class DormandPrince {
 public:
  /// f(t, y, dy) writes y' into dy (sized like y); it must not resize it.
  using Rhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy)>;

  /// Starts at (t0, y0). The first step is chosen from the size of y0 and f(t0, y0)
  /// (Hairer et al. Sec. II.4, "starting step size") unless `h0` > 0.
  DormandPrince(Rhs f, double t0, Eigen::VectorXd y0, AdaptiveOptions options, double h0 = 0.0);

  /// Integrates to t_target >= time(). Throws std::runtime_error when the step count
  /// exceeds max_steps or the step size underflows (a stiff or singular system).
  void advance_to(double t_target);

  /// Starts the next step afresh from the current (t, y): re-evaluates f there instead of
  /// reusing the last stage (first same as last), keeping the proposed step. For a time
  /// where f is not smooth in t (an event): no stage of the next step then carries values
  /// from before it, even where f itself jumps.
  void restart();

  /// The current time and state.
  double time() const { return t_; }
  /// The state at time().
  const Eigen::VectorXd& state() const { return y_; }
  /// Counters so far.
  const AdaptiveStats& stats() const { return stats_; }
  /// The step the controller proposes next.
  double next_step() const { return h_; }

 private:
  double error_norm(const Eigen::VectorXd& err, const Eigen::VectorXd& y_new) const;
  double initial_step();

  Rhs f_;
  double t_;
  Eigen::VectorXd y_;
  AdaptiveOptions opt_;
  double h_ = 0.0;
  AdaptiveStats stats_;
  // Stage derivatives and work vectors, sized once.
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_, ytmp_, ynew_, err_;
};

}  // namespace vmbeam::series
