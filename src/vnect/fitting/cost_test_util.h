#pragma once

#include <vector>

#include <ceres/cost_function.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "vnect/fitting/pose_model.h"

namespace vnect::fitting::testing {

// Ceres' cost (1/2 Σ r²) of a term of x alone at x.
inline double TermCost(const ceres::CostFunction& term, const Eigen::VectorXd& x) {
  std::vector<double> r(term.num_residuals());
  const double* parameters[] = {x.data()};
  EXPECT_TRUE(term.Evaluate(parameters, r.data(), nullptr));
  double sum = 0;
  for (double v : r) sum += v * v;
  return 0.5 * sum;
}

// The term's analytic Jacobian at x against Ceres' numeric one (Ridders' method, whose first steps
// are 1 % of each parameter: probe a one-sided term away from its kink).
inline void ExpectGradientsMatch(const ceres::CostFunction& term, const Eigen::VectorXd& x,
                                 double relative_precision = 1e-5) {
  ceres::NumericDiffOptions numeric_options;
  numeric_options.relative_step_size = 1e-7;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(&term, no_manifolds, numeric_options);
  ceres::GradientChecker::ProbeResults results;
  const double* parameters[] = {x.data()};
  EXPECT_TRUE(checker.Probe(parameters, relative_precision, &results)) << results.error_log;
}

}  // namespace vnect::fitting::testing
