// The load stiffness of end forces that follow the deflected end tangents (follower loads).
#pragma once

#include "fem/assembler.h"

namespace vmbeam::fem {

/// A force P_aft acting -x at the aft end x = -L/2 and P_fwd acting +x at the forward end
/// x = +L/2 (tension positive, the axial force the lateral equation sees at the ends) turn
/// with the end slopes y'(+-L/2) when they are followers: their lateral components
/// P_fwd y'(+L/2) and -P_aft y'(-L/2) move to the left as K_F = -[P N N'^T]_{-L/2}^{+L/2},
/// one entry per end, in the (y, theta) row/column of the end node (docs/flow_terms.md
/// Sec. 5). It cancels the end term of int P N'N'^T dx on a rigid rotation, so the rotation
/// about the centre of mass is a zero mode of K_EI + K_G + K_F. Not symmetric.
class FollowerEndLoads {
 public:
  /// Finds the value positions of (y, theta) at both end nodes on the lateral (or frame)
  /// pattern of `assembler`, once.
  FollowerEndLoads(const Mesh& mesh, const Assembler& assembler, const SparseMatrix& pattern);
  /// Adds K_F for the end forces to A's values (A on the same pattern).
  void add(double P_aft, double P_fwd, SparseMatrix& A) const;
  /// The lateral dofs y and theta of the aft and forward end nodes.
  int aft_y() const { return aft_y_; }
  int fwd_y() const { return fwd_y_; }

 private:
  int aft_y_ = 0, fwd_y_ = 0;
  int aft_pos_ = 0, fwd_pos_ = 0;  // value positions of (y, theta) at each end
};

}  // namespace vmbeam::fem
