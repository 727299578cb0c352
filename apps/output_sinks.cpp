#include "apps/output_sinks.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "apps/field_sampling.h"
#include "apps/model_builder.h"
#include "numerics/csv_text.h"

namespace vmbeam::app {

namespace {

// 10^k for k = 0 .. 27: exact in the x87 extended format (5^27 < 2^64).
constexpr long double kPow10[28] = {1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
                                    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
                                    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};

// |x| 10^k with one rounding of the 64-bit significand (relative error below 2^-64).
long double scaled(double a, int k) { return k >= 0 ? a * kPow10[k] : a / kPow10[-k]; }

// "00" .. "99".
constexpr std::array<char, 200> kPairs = [] {
  std::array<char, 200> p{};
  for (int i = 0; i < 100; ++i) {
    p[2 * i] = static_cast<char>('0' + i / 10);
    p[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return p;
}();

// The six decimal digits of n < 10^6 into d[0..5].
void six_digits(char* d, std::uint32_t n) {
  const std::uint32_t a = n / 10000, b = n / 100 % 100, c = n % 100;
  std::memcpy(d, &kPairs[2 * a], 2);
  std::memcpy(d + 2, &kPairs[2 * b], 2);
  std::memcpy(d + 4, &kPairs[2 * c], 2);
}

}  // namespace

char* history_number_text(char* first, double x) {
  constexpr int P = 12;
  const double a = std::abs(x);
  if (a == 0.0) {  // "0" or "-0" (a field at rest writes many)
    if (std::signbit(x)) *first++ = '-';
    *first++ = '0';
    return first;
  }
  if (!(a >= 1e-15 && a < 1e38)) return numerics::general_text(first, x, P);  // tiny, huge, nan
  // X = floor(log10 a) is E or E + 1 for E = floor(b log10 2), a in [2^b, 2^(b+1)) with b the
  // binary exponent (a is normal here); 78913 / 2^18 is log10 2 to 3e-7, and the shift
  // floors (Ryu's log10Pow2, Adams 2018). Should it ever land on E + 1, y falls below 10^11
  // and the text is left to general_text.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int b = static_cast<int>(bits >> 52) - 1023;
  int X = (b * 78913) >> 18;
  long double y = scaled(a, P - 1 - X);
  if (y >= 1e12L) y = scaled(a, P - 1 - ++X);
  // y is within 1e12 * 2^-63 < 2e-7 of the exact a 10^(11 - X): round half to even is only
  // in doubt within that of a tie, and printf rounds the exact value; leave those to it.
  auto n = static_cast<std::uint64_t>(y);
  const long double frac = y - static_cast<long double>(n);
  if (std::abs(frac - 0.5L) < 1e-6L) return numerics::general_text(first, x, P);
  if (frac > 0.5L) ++n;
  if (n >= 1000000000000ULL) {  // 999999999999.5 and up rounds to 10^12
    n /= 10;
    ++X;
  }
  if (n < 100000000000ULL) return numerics::general_text(first, x, P);  // not reached
  char d[P];
  six_digits(d, static_cast<std::uint32_t>(n / 1000000));
  six_digits(d + 6, static_cast<std::uint32_t>(n % 1000000));
  int len = P;  // significant digits left once the trailing zeros are dropped (%g, no '#')
  while (len > 1 && d[len - 1] == '0') --len;
  char* out = first;
  if (x < 0) *out++ = '-';
  if (X >= -4 && X < P) {  // %f with P - 1 - X decimals
    if (X >= 0) {
      for (int i = 0; i <= X; ++i) *out++ = d[i];
      if (len > X + 1) {
        *out++ = '.';
        for (int i = X + 1; i < len; ++i) *out++ = d[i];
      }
    } else {
      *out++ = '0';
      *out++ = '.';
      for (int i = 0; i < -X - 1; ++i) *out++ = '0';
      for (int i = 0; i < len; ++i) *out++ = d[i];
    }
  } else {  // %e with P - 1 decimals: d.ddde+XX
    *out++ = d[0];
    if (len > 1) {
      *out++ = '.';
      for (int i = 1; i < len; ++i) *out++ = d[i];
    }
    *out++ = 'e';
    *out++ = X < 0 ? '-' : '+';
    const int e = std::abs(X);  // below 100 in this range
    *out++ = static_cast<char>('0' + e / 10);
    *out++ = static_cast<char>('0' + e % 10);
  }
  return out;
}

HistorySink::HistorySink(const OutputFolder& folder, std::string name) : HistorySink(folder, std::move(name), false) {}

HistorySink::HistorySink(const OutputFolder& folder, std::string name, bool planar)
    : name_(std::move(name)), file_(folder.create(name_)), planar_(planar) {
  file_.precision(12);
  file_.write(history_header() + (planar_ ? planar_history_header() : std::string()) + "\n");
}

void HistorySink::observe(const dyn::TransientView& v) {
  if (planar_ && v.planar) {
    write(sample_history(v), planar_values(v));
  } else {
    add(sample_history(v));
  }
}

std::string planar_history_header() { return ",Y,Ydot,theta,theta_dot,flight_path_angle"; }

std::array<double, 5> planar_values(const dyn::TransientView& v) {
  const dyn::PlanarState& s = *v.planar;
  return {s.Y, s.Ydot, v.theta0 + s.phi, s.phidot, dyn::flight_path_angle(s, v.theta0)};
}

void HistorySink::add(const HistoryRow& row) { write(row, {}); }

void HistorySink::write(const HistoryRow& row, std::span<const double> extra) {
  // history_values' columns and then the extra ones, at the stream's 12 digits, formatted by
  // history_number_text on the stack and written once: a row costs a small part of a step even
  // with output.every = 1 (docs/benchmark.md, "The output row").
  constexpr std::size_t max_values = 19 + 5;
  std::array<double, max_values> vals;
  const auto base = history_values(row);
  const std::size_t n = base.size() + std::min(extra.size(), max_values - base.size());
  std::copy(base.begin(), base.end(), vals.begin());
  std::copy_n(extra.begin(), n - base.size(), vals.begin() + base.size());
  char text[max_values * (numerics::general_text_max + 1) + 1];
  char* end = text;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) *end++ = ',';
    end = history_number_text(end, vals[i]);
  }
  *end++ = '\n';
  file_.write(std::string_view(text, static_cast<std::size_t>(end - text)));
}

ShapesSink::ShapesSink(const OutputFolder& folder) : file_(folder.create("shapes.csv")) {
  file_.precision(12);
  file_.write("t,x,u,y,P\n");
}

void ShapesSink::observe(const dyn::TransientView& v) {
  if (v.shape) file_.write([&](std::ostream& os) { write_shape(os, v); });
}

VtkSink::VtkSink(const OutputFolder& folder, const fem::Body& body, const fluid::GasProperties& gas, int every)
    : folder_(folder),
      body_(body),
      gas_(gas),
      every_(every),
      flow_(body, body.mesh().x),
      x_(body.mesh().x.size()),
      y_(x_.size()),
      u_(x_.size()),
      deflection_(x_.size()),
      slope_(x_.size()),
      P_(x_.size()),
      m_(x_.size()),
      p_(x_.size()),
      v_gas_(x_.size()),
      mdot_(x_.size()) {}

void VtkSink::observe(const dyn::TransientView& v) {
  const long k = outputs_++;
  if (!v.shape && !(every_ > 0 && k % every_ == 0)) return;
  const fem::Mesh& mesh = body_.mesh();
  const int n = mesh.node_count(), ne = mesh.element_count();
  const double p = v.loads->ends.p;
  const double rho = fluid::density(gas_, p);
  flow_.mass_flow(v.t, mdot_);
  for (int i = 0; i < n; ++i) {
    const int left = std::max(i - 1, 0), right = std::min(i, ne - 1);
    const double xi = mesh.x[i];
    u_[i] = (*v.u)[i];
    deflection_[i] = (*v.y)[2 * i];
    slope_[i] = (*v.y)[2 * i + 1];
    x_[i] = xi + u_[i];
    y_[i] = deflection_[i];
    P_[i] = 0.5 * ((*v.P)[left] + (*v.P)[right]);
    // m(x, t) may jump at a segment boundary or a burning front: the mean of both sides.
    m_[i] = 0.5 * (body_.line_mass(left, xi, v.t) + body_.line_mass(right, xi, v.t));
    p_[i] = p;
    // The gas runs aft (-x) at Mdot / (rho A_F) (4.4); no gas, no velocity.
    v_gas_[i] = rho > 0.0 && v.loads->flow_area > 0.0 ? -mdot_[i] / (rho * v.loads->flow_area) : 0.0;
  }
  const PointArray arrays[] = {{"u", u_},         {"y", deflection_}, {"theta", slope_},  {"P", P_},
                               {"m", m_},         {"pressure", p_},   {"gas_velocity", v_gas_}};
  const std::string name = fmt::format("fields_{:06d}.vtu", pvd_.size());
  CheckedFile file = folder_.create(name);
  write_vtu_line(file, x_, y_, arrays);
  file.close();
  pvd_.add(v.t, name);
}

void VtkSink::close() {
  CheckedFile file = folder_.create("fields.pvd");
  pvd_.write(file);
  file.close();
}

std::string VtkSink::files() const { return fmt::format("fields.pvd ({} .vtu files)", pvd_.size()); }

std::vector<std::unique_ptr<OutputSink>> transient_sinks(const Deck& deck, const OutputFolder& folder,
                                                         const fem::Body& body) {
  std::vector<std::unique_ptr<OutputSink>> sinks;
  sinks.push_back(std::make_unique<HistorySink>(folder, "history.csv", deck.model.flight == dyn::FlightModel::planar));
  sinks.push_back(std::make_unique<ShapesSink>(folder));
  if (deck.output.vtk) {
    sinks.push_back(std::make_unique<VtkSink>(folder, body, flow_model(deck).gas, deck.output.vtk_every));
  }
  return sinks;
}

dyn::TransientView framed_view(const dyn::TransientView& v, OutputFrame frame) {
  if (frame == OutputFrame::mean_axes) return v;
  dyn::TransientView c = v;
  c.u = v.u_case;
  c.y = v.y_case;
  c.rigid = v.rigid_case;
  return c;
}

std::string file_list(const std::vector<std::unique_ptr<OutputSink>>& sinks) {
  std::string s;
  for (std::size_t i = 0; i < sinks.size(); ++i) {
    if (i > 0) s += i + 1 == sinks.size() ? " and " : ", ";
    s += sinks[i]->files();
  }
  return s;
}

}  // namespace vmbeam::app
