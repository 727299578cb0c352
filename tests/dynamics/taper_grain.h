// Non-uniform grains for the tests of the moving centre of mass, the mass balance and the Galerkin series.
#pragma once

#include <algorithm>

#include "fem/grain.h"

namespace vmbeam::test {

/// m_prop(x, t) = (a + b x)(1 - t / t_b) until t_b, then zero: a linear taper that burns
/// out everywhere at once (its shape, and so its own centre of mass, stays fixed).
class TaperGrain final : public fem::Grain {
 public:
  TaperGrain(double a, double b, double t_b) : a_(a), b_(b), tb_(t_b) {}
  double mass(double x, double t) const override {
    return t >= tb_ ? 0.0 : (a_ + b_ * x) * (1.0 - std::max(t, 0.0) / tb_);
  }
  double rate(double x, double t) const override { return (t >= 0.0 && t < tb_) ? -(a_ + b_ * x) / tb_ : 0.0; }
  double burnout_time() const override { return tb_; }

 private:
  double a_, b_, tb_;
};

/// m_prop(x, t) = m0(x) (1 - t / t_b(x)) until t_b(x), then zero, with m0 = a + b x and the
/// local burnout time t_b(x) = t0 + s x linear in x: each point burns out at its own time,
/// so the burn front sweeps the body and the rate jumps across it.
class SweptGrain final : public fem::Grain {
 public:
  /// The body spans [-L/2, L/2]; the local burnout times must stay positive on it.
  SweptGrain(double a, double b, double t0, double s, double L)
      : a_(a), b_(b), t0_(t0), s_(s), burnout_(std::max(local_burnout(-0.5 * L), local_burnout(0.5 * L))) {}
  double local_burnout(double x) const { return t0_ + s_ * x; }
  double mass(double x, double t) const override {
    const double tb = local_burnout(x);
    return t >= tb ? 0.0 : (a_ + b_ * x) * (1.0 - std::max(t, 0.0) / tb);
  }
  double rate(double x, double t) const override {
    const double tb = local_burnout(x);
    return (t >= 0.0 && t < tb) ? -(a_ + b_ * x) / tb : 0.0;
  }
  double burnout_time() const override { return burnout_; }

 private:
  double a_, b_, t0_, s_;
  double burnout_;
};

}  // namespace vmbeam::test
