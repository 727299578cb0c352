// Mass balance of the burn over a whole burn: what leaves the grain passes the nozzle (paper 4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/rocket_loads.h"
#include "fem/quasi_static_force.h"
#include "fluid/pressure_history.h"
#include "numerics/gauss_legendre.h"
#include "taper_grain.h"

using namespace vmbeam;

namespace {

// The grain tapers from 0.015 aft to 0.009 forward (lb s^2/in^2) and each point burns out at
// its own time, from 0.02 s at the nozzle to 0.04 s at the closed end: the burn front sweeps
// the 100 in body at 5000 in/s, so the mass flow through a station is not a fixed fraction of
// the nozzle's, and the rate jumps across the front inside the elements it crosses.
constexpr double kL = 100.0, kA = 0.012, kB = -6e-5, kT0 = 0.03, kS = 2e-4;

// The propellant initially forward of x: int_x^{L/2} (a + b xi) dxi.
double propellant_forward_of(double x) {
  const double h = 0.5 * kL;
  return kA * (h - x) + 0.5 * kB * (h * h - x * x);
}

}  // namespace

// Over the whole burn the gas that flows through each station, int Mdot(x, t) dt with Mdot =
// -int_x^{L/2} m_t (4.1), is the propellant that was forward of it, and at the nozzle it is all
// of the propellant, which is also what the body's mass lost. The loads' nozzle flow (what the
// jet-momentum gimbal turns, 3.27) is the same Mdot(-L/2) at every time to 1e-12 of its peak. Tolerance:
// 1e-6 of the propellant; observed 1.4e-7. Neither quadrature is exact here: the 6-point
// Gauss rule in x sees a rate that jumps at the front inside an element (an O(h) error at an
// instant, which the front's crossing of the element averages out), and the composite
// 4-point rule in t (1e-5 s panels, the front crossing an element in 5e-4 s) sees the kinks
// of Mdot(x, t) where the front passes the Gauss points.
TEST(MassBalance, WhatBurnsForwardOfAStationFlowsPastIt) {
  fem::Section s{30e6, 7.53, 10.48, 0.002};
  const auto grain = std::make_shared<test::SweptGrain>(kA, kB, kT0, kS, kL);
  const fem::Body body(fem::make_mesh({{kL, 40, 1.0}}), {s}, {grain}, {});
  const std::vector<double> stations{-50.0, -31.0, -10.0, 0.0, 17.3, 35.0, 50.0};
  const fem::QuasiStaticAxialForce flow_profile(body, stations);

  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.gimbal.angle = 0.02;  // so that the loads evaluate the nozzle flow
  f.validate();
  const dyn::RocketLoads loads(body, f);

  const double t_end = grain->burnout_time() + 0.005;
  const numerics::GaussRule& rule = numerics::gauss_legendre(4);
  const int panels = static_cast<int>(std::ceil(t_end / 1e-5));
  std::vector<double> passed(stations.size(), 0.0), Mdot(stations.size());
  double nozzle_passed = 0.0, worst_mismatch = 0.0, peak = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = t_end * p / panels, b = t_end * (p + 1) / panels;
    for (int q = 0; q < rule.size(); ++q) {
      const double t = 0.5 * (a + b) + 0.5 * (b - a) * rule.points[q];
      const double w = 0.5 * (b - a) * rule.weights[q];
      flow_profile.mass_flow(t, Mdot);
      for (std::size_t k = 0; k < stations.size(); ++k) passed[k] += w * Mdot[k];
      const double nozzle = loads.at(t).nozzle_mass_flow;
      nozzle_passed += w * nozzle;
      worst_mismatch = std::max(worst_mismatch, std::abs(nozzle - Mdot[0]));
      peak = std::max(peak, std::abs(Mdot[0]));
    }
  }
  const double total = propellant_forward_of(-0.5 * kL);
  ASSERT_NEAR(total, 1.2, 1e-12);  // 0.012 x 100
  for (std::size_t k = 0; k < stations.size(); ++k) {
    EXPECT_NEAR(passed[k], propellant_forward_of(stations[k]), 1e-6 * total) << "x = " << stations[k];
  }
  EXPECT_NEAR(passed.back(), 0.0, 1e-15);  // nothing flows through the closed forward end
  EXPECT_NEAR(nozzle_passed, total, 1e-6 * total);
  EXPECT_LT(worst_mismatch, 1e-12 * peak);
  // The body lost exactly the propellant (its case mass stays).
  const double lost = body.mass_moments(0.0).mass - body.mass_moments(t_end).mass;
  EXPECT_NEAR(lost, total, 1e-12 * total);
}
