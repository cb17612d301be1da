#pragma once
// Random test inputs from a generator the test seeds itself: a test's inputs
// are then fixed by its own seed, whichever tests ran before it in the
// process. Not Eigen's Random(): it draws from std::rand's process-wide state.

#include <random>

#include <Eigen/Core>

namespace varm::test {

/// n entries drawn uniformly from [lo, hi), in index order.
inline Eigen::VectorXd random_vector(std::mt19937& rng, Eigen::Index n, double lo = -1.0, double hi = 1.0) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// rows x cols entries drawn uniformly from [lo, hi), in column-major order.
inline Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols, double lo = -1.0,
                                     double hi = 1.0) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  return m;
}

}  // namespace varm::test
