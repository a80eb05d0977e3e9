#include "vfbeam/solvers/inverse/identifiability.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/SVD>

#include "vfbeam/core/posture_equations.hpp"

namespace vfbeam {

std::vector<double> Identifiability::singular_values() const {
  std::vector<double> v;
  for (const ActivationDirection& d : directions) v.push_back(d.singular_value);
  return v;
}

namespace {

/// "a_lca + 0.98 a_ia - 0.21 a_ta": the weights relative to the largest, those below 0.1 of it
/// left out; the sign chosen so that the largest is positive.
std::string in_words(const std::array<double, 5>& w) {
  int big = 0;
  for (int k = 1; k < 5; ++k)
    if (std::abs(w[k]) > std::abs(w[big])) big = k;
  const double scale = w[big];
  std::string s;
  for (int k = 0; k < 5; ++k) {
    const double c = w[k] / scale;
    if (std::abs(c) < 0.1) continue;
    const std::string name = std::string("a_") + kMuscleNames[k];
    char num[32];
    std::snprintf(num, sizeof num, "%.2g ", std::abs(c));
    const std::string coef = std::abs(std::abs(c) - 1.0) < 0.005 ? "" : num;
    if (s.empty())
      s = (c < 0 ? "-" : "") + coef + name;
    else
      s += (c < 0 ? " - " : " + ") + coef + name;
  }
  return s;
}

bool is_determined(const ActivationDirection& d) { return d.half_width <= 0.5; }

}  // namespace

const char* to_string(Determination d) {
  switch (d) {
    case Determination::well_determined: return "well determined";
    case Determination::determined: return "determined";
    case Determination::poorly_determined: return "poorly determined";
    case Determination::not_determined: return "not determined";
  }
  return "?";
}

Determination determination_of(double half_width) {
  if (half_width <= 0.1) return Determination::well_determined;
  if (half_width <= 0.5) return Determination::determined;
  if (half_width <= 1.0) return Determination::poorly_determined;
  return Determination::not_determined;
}

Identifiability analyse_identifiability(const Eigen::MatrixXd& S, const std::vector<Muscle>& muscles) {
  Identifiability id;
  const int k = static_cast<int>(muscles.size());
  if (k == 0) return id;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(S, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();  // descending, min(rows, k) values
  for (int i = 0; i < k; ++i) {
    ActivationDirection d;
    d.singular_value = i < sv.size() ? sv[i] : 0.0;
    for (int j = 0; j < k; ++j) d.weights[muscles[static_cast<std::size_t>(j)]] = svd.matrixV()(j, i);
    d.half_width = d.singular_value > 0 ? kNormalQuantile95 / d.singular_value : std::numeric_limits<double>::infinity();
    d.combination = in_words(d.weights);
    d.determination = determination_of(d.half_width);
    id.directions.push_back(d);
  }
  int determined = 0;
  for (const ActivationDirection& d : id.directions) determined += is_determined(d) ? 1 : 0;
  if (determined == k) {
    id.summary = k == 1 ? "the fitted activation is determined"
                 : k == 2 ? "both fitted activations are determined"
                          : "all " + std::to_string(k) + " fitted activations are determined";
  } else if (determined == 0) {
    id.summary = "no combination of the fitted activations is determined";
  } else {
    std::string list;
    for (int i = 0; i < determined; ++i)
      list += (i == 0 ? "" : (i + 1 == determined ? " and " : ", ")) + id.directions[static_cast<std::size_t>(i)].combination;
    id.summary = "only " + list + (determined == 1 ? " is" : " are") + " determined; " +
                 std::to_string(k - determined) + " combination" + (k - determined == 1 ? " is" : "s are") +
                 " not (least determined: " + id.directions.back().combination + ")";
  }
  return id;
}

Eigen::MatrixXd linearised_covariance(const Eigen::MatrixXd& S) {
  const Eigen::Index k = S.cols();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(S, Eigen::ComputeFullV);
  Eigen::VectorXd sv = Eigen::VectorXd::Zero(k);
  sv.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::MatrixXd& V = svd.matrixV();
  const double cutoff = 1e-12 * (sv.size() > 0 ? sv[0] : 0.0);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, k);
  std::vector<bool> infinite(static_cast<std::size_t>(k), false);
  for (Eigen::Index i = 0; i < k; ++i) {
    if (sv[i] > cutoff && sv[i] > 0) {
      C += V.col(i) * V.col(i).transpose() / (sv[i] * sv[i]);
    } else {
      for (Eigen::Index j = 0; j < k; ++j)
        if (std::abs(V(j, i)) > 1e-8) infinite[static_cast<std::size_t>(j)] = true;
    }
  }
  for (Eigen::Index j = 0; j < k; ++j) {
    if (!infinite[static_cast<std::size_t>(j)]) continue;
    C.row(j).setConstant(std::numeric_limits<double>::quiet_NaN());
    C.col(j).setConstant(std::numeric_limits<double>::quiet_NaN());
    C(j, j) = std::numeric_limits<double>::infinity();
  }
  return C;
}

Eigen::MatrixXd determined_covariance(const Eigen::MatrixXd& S, double relative_cutoff) {
  const Eigen::Index k = S.cols();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(S, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double cutoff = relative_cutoff * (sv.size() > 0 ? sv[0] : 0.0);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > cutoff && sv[i] > 0) C += svd.matrixV().col(i) * svd.matrixV().col(i).transpose() / (sv[i] * sv[i]);
  return C;
}

}  // namespace vfbeam
