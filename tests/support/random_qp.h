// Seeded random convex QPs shaped like the MPC and WBIC problems, shared by the tests
// and the benchmarks.
#pragma once

#include <random>

#include "qp/friction.h"
#include "qp/problem.h"

namespace mmc::qp::testing {

struct MpcShape {
  int horizon = 10;
  bool eliminate_swing = false;  // drop swing feet's variables (trot: 2 of 4 in contact)
  double alpha = 4e-5;           // force regularisation, as in the MPC
  double mu = 0.4;
  double f_max = 120.0;
};

// Condensed-MPC-like QP: H = 2 (B^T S B + alpha I) with a random B of 13 rows per step,
// a friction pyramid (4 rows) per foot and step, 0 <= f_z <= f_max. With swing feet kept,
// their f_z bounds are [0, 0].
inline QpProblem RandomMpcQp(std::mt19937_64& rng, const MpcShape& shape) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::bernoulli_distribution coin(0.5);
  const int steps = shape.horizon;
  std::vector<int> contact(4 * steps);
  // a trot: diagonal pairs alternate, switching at a random step
  const int phase = std::uniform_int_distribution<int>(0, steps)(rng);
  const bool flip = coin(rng);
  for (int k = 0; k < steps; ++k) {
    const bool first = (k < phase) != flip;
    contact[4 * k + 0] = contact[4 * k + 3] = first;
    contact[4 * k + 1] = contact[4 * k + 2] = !first;
  }
  std::vector<int> feet;  // (step, foot) pairs with variables
  for (int k = 0; k < steps; ++k) {
    for (int f = 0; f < 4; ++f) {
      if (!shape.eliminate_swing || contact[4 * k + f]) feet.push_back(4 * k + f);
    }
  }
  const int n = 3 * static_cast<int>(feet.size());
  const int rows_b = 13 * steps;
  Eigen::MatrixXd B(rows_b, n);
  for (int i = 0; i < rows_b; ++i) {
    for (int j = 0; j < n; ++j) B(i, j) = 0.05 * normal(rng);
  }
  Eigen::VectorXd s(rows_b), ref(rows_b);
  for (int i = 0; i < rows_b; ++i) s[i] = std::exp(2.0 * normal(rng)), ref[i] = 5.0 * normal(rng);
  QpProblem p;
  const int m = 4 * static_cast<int>(feet.size());
  p.Resize(n, m);
  p.H = 2.0 * (B.transpose() * s.asDiagonal() * B);
  p.H.diagonal().array() += 2.0 * shape.alpha;
  p.g = -2.0 * B.transpose() * s.asDiagonal() * ref;
  for (int f = 0; f < static_cast<int>(feet.size()); ++f) {
    SetFrictionPyramid(&p, 4 * f, 3 * f, shape.mu, contact[feet[f]] ? shape.f_max : 0.0);
  }
  return p;
}

// WBIC-like QP over (delta_fb (6), F (3 per contact)): weights 0.1 and 1.0 (scaled by a
// random factor), 6 floating-base equalities, friction pyramid, 0 <= f_z <= 1500.
inline QpProblem RandomWbicQp(std::mt19937_64& rng, int contacts) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 6 + 3 * contacts, m = 6 + 4 * contacts;
  QpProblem p;
  p.Resize(n, m);
  for (int i = 0; i < n; ++i) p.H(i, i) = (i < 6 ? 0.1 : 1.0) * std::exp(0.3 * normal(rng));
  for (int i = 0; i < n; ++i) p.g[i] = normal(rng);
  // floating-base rows: M_fb delta - J_c^T F = rhs, with a positive weight to carry
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) p.A(i, j) = (i == j ? 9.0 : 0.0) + 0.3 * normal(rng);
    for (int c = 0; c < contacts; ++c) {
      for (int k = 0; k < 3; ++k) p.A(i, 6 + 3 * c + k) = -((i % 3 == k) ? 1.0 : 0.0) - 0.2 * normal(rng);
    }
    p.lb[i] = p.ub[i] = (i == 2 ? -90.0 : 5.0 * normal(rng));
  }
  for (int c = 0; c < contacts; ++c) SetFrictionPyramid(&p, 6 + 4 * c, 6 + 3 * c, 0.4, 1500.0);
  return p;
}

}  // namespace mmc::qp::testing
