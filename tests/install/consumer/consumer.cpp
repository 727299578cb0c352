// Uses the installed libraries through their installed headers: the rigid acceleration of
// (5.8) and a bar element's stiffness, each against its closed form. Exit 0 when both hold.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dynamics/rigid_flight.h"
#include "fem/element_kernels.h"

int main() {
  // M X'' = T - M g sin(theta): T = 1000, M = 2, g = 10, vertical flight gives 490 exactly.
  const double a = vmbeam::dyn::rigid_acceleration(1000.0, 2.0, 10.0, std::numbers::pi / 2.0);
  // The linear bar's stiffness is EA/h [[1, -1], [-1, 1]] (Hughes 2000, Sec. 1.7).
  const auto k = vmbeam::fem::bar_stiffness(2.0e8, 4.0);
  const bool ok = std::abs(a - 490.0) <= 1e-12 * 490.0 && std::abs(k(0, 0) - 5.0e7) <= 1e-6 &&
                  std::abs(k(0, 1) + 5.0e7) <= 1e-6;
  std::printf("rigid acceleration %.17g (490), bar stiffness %.17g %.17g (5e7, -5e7): %s\n", a, k(0, 0),
              k(0, 1), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
