// A plain-text QP format for recorded problems: a line "qp NAME n m", then H (n rows),
// g, A (m rows), lb, ub, xl, xu, numbers separated by spaces, "inf" for infinity.
#pragma once

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "qp/problem.h"

namespace mmc::qp::testing {

struct NamedQp {
  std::string name;
  QpProblem problem;
};

inline void WriteQp(std::ostream& out, const std::string& name, const QpProblem& p) {
  const int n = p.num_vars(), m = p.num_rows();
  out << "qp " << name << " " << n << " " << m << "\n" << std::setprecision(17);
  auto row = [&](auto&& get, int len) {
    for (int j = 0; j < len; ++j) out << (j ? " " : "") << get(j);
    out << "\n";
  };
  for (int i = 0; i < n; ++i) row([&](int j) { return p.H(i, j); }, n);
  row([&](int j) { return p.g[j]; }, n);
  for (int i = 0; i < m; ++i) row([&](int j) { return p.A(i, j); }, n);
  for (const Eigen::VectorXd* v : {&p.lb, &p.ub}) row([&](int j) { return (*v)[j]; }, m);
  for (const Eigen::VectorXd* v : {&p.xl, &p.xu}) row([&](int j) { return (*v)[j]; }, n);
}

inline std::vector<NamedQp> ReadQps(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<NamedQp> qps;
  std::string tag;
  auto number = [&]() {
    std::string t;
    in >> t;
    if (t == "inf") return kInf;
    if (t == "-inf") return -kInf;
    return std::stod(t);
  };
  while (in >> tag) {
    if (tag != "qp") throw std::runtime_error(path + ": expected 'qp', got '" + tag + "'");
    NamedQp q;
    int n, m;
    in >> q.name >> n >> m;
    q.problem.Resize(n, m);
    QpProblem& p = q.problem;
    for (int i = 0; i < n; ++i) for (int j = 0; j < n; ++j) p.H(i, j) = number();
    for (int j = 0; j < n; ++j) p.g[j] = number();
    for (int i = 0; i < m; ++i) for (int j = 0; j < n; ++j) p.A(i, j) = number();
    for (Eigen::VectorXd* v : {&p.lb, &p.ub}) for (int j = 0; j < m; ++j) (*v)[j] = number();
    for (Eigen::VectorXd* v : {&p.xl, &p.xu}) for (int j = 0; j < n; ++j) (*v)[j] = number();
    if (!in) throw std::runtime_error(path + ": truncated QP '" + q.name + "'");
    qps.push_back(std::move(q));
  }
  return qps;
}

}  // namespace mmc::qp::testing
