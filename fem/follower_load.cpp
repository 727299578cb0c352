#include "fem/follower_load.h"

#include <stdexcept>

namespace vmbeam::fem {

namespace {

int value_position(const SparseMatrix& A, int row, int col) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int k = outer[col]; k < outer[col + 1]; ++k)
    if (inner[k] == row) return k;
  throw std::invalid_argument("FollowerEndLoads: end entry not in the pattern");
}

}  // namespace

FollowerEndLoads::FollowerEndLoads(const Mesh& mesh, const Assembler& assembler, const SparseMatrix& pattern) {
  const int off = lateral_offset(assembler.field());
  if (off < 0) throw std::invalid_argument("FollowerEndLoads: needs lateral dofs");
  const int dpn = dofs_per_node(assembler.field());
  int aft = 0, fwd = 0;
  for (int n = 0; n < mesh.node_count(); ++n) {
    if (mesh.x[n] < mesh.x[aft]) aft = n;
    if (mesh.x[n] > mesh.x[fwd]) fwd = n;
  }
  aft_y_ = aft * dpn + off;
  fwd_y_ = fwd * dpn + off;
  aft_pos_ = value_position(pattern, aft_y_, aft_y_ + 1);
  fwd_pos_ = value_position(pattern, fwd_y_, fwd_y_ + 1);
}

void FollowerEndLoads::add(double P_aft, double P_fwd, SparseMatrix& A) const {
  // -[P N N'^T]: at +L/2 only N_y = 1 and N'_theta = 1 are non-zero, at -L/2 the same with
  // the sign of the lower limit.
  double* v = A.valuePtr();
  v[fwd_pos_] -= P_fwd;
  v[aft_pos_] += P_aft;
}

}  // namespace vmbeam::fem
