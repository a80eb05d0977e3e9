#pragma once
/// \file cost_below.hpp
/// (private to solvers/inverse) A Ceres callback that ends a local fit once its cost is low enough.
#include <ceres/ceres.h>

namespace vfbeam::fit_detail {

/// Stops Ceres once the cost is at most `target` (a profile point only needs to know that).
class CostBelow final : public ceres::IterationCallback {
public:
  explicit CostBelow(double target) : target_(target) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return s.cost <= target_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

private:
  double target_;
};

}  // namespace vfbeam::fit_detail
