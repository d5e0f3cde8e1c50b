// The linearised friction cone used by the MPC and the WBIC.
#pragma once

#include "qp/problem.h"

namespace mmc::qp {

// For the force (f_x, f_y, f_z) at columns col..col+2 of p, writes rows row..row+3:
//   f_x - mu f_z <= 0,  f_x + mu f_z >= 0,  f_y - mu f_z <= 0,  f_y + mu f_z >= 0
// and the bound 0 <= f_z <= fz_max. The rows must be zero on entry.
inline void SetFrictionPyramid(QpProblem* p, int row, int col, double mu, double fz_max) {
  for (int axis = 0; axis < 2; ++axis) {
    const int r = row + 2 * axis;
    p->A(r, col + axis) = 1.0;
    p->A(r, col + 2) = -mu;
    p->lb[r] = -kInf;
    p->ub[r] = 0.0;
    p->A(r + 1, col + axis) = 1.0;
    p->A(r + 1, col + 2) = mu;
    p->lb[r + 1] = 0.0;
    p->ub[r + 1] = kInf;
  }
  p->xl[col + 2] = 0.0;
  p->xu[col + 2] = fz_max;
}

}  // namespace mmc::qp
