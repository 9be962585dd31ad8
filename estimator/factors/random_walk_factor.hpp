#pragma once
// A 3-vector that changes slowly between states i and j (a random walk of density sigma per sqrt(s)):
//
//   r = (x_j - x_i) / (sigma sqrt(t_j - t_i)).
//
// The radar and leg velocity biases' random walks (paper eq. (3), and the leg bias of §IV-B), and the
// motion prior on the body velocity that keeps the graph well posed through frames no sensor measured.
#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace coral::estimator {

struct RandomWalkFactor {
  RandomWalkFactor(double sigma, double dt) : inverse_sigma(1.0 / (sigma * std::sqrt(dt))) {}

  template <typename T>
  bool operator()(const T* x_i, const T* x_j, T* residual) const {
    for (int k = 0; k < 3; ++k) residual[k] = (x_j[k] - x_i[k]) * inverse_sigma;
    return true;
  }

  static ceres::CostFunction* Create(double sigma, double dt) {
    return new ceres::AutoDiffCostFunction<RandomWalkFactor, 3, 3, 3>(new RandomWalkFactor(sigma, dt));
  }

  double inverse_sigma;
};

}  // namespace coral::estimator
