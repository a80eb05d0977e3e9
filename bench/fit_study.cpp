// The fit's statistical study (issue: a fit that finds the global answer): for the README's
// hourglass and bowed examples and the end points of the paper's five maneuvers, `draws` seeded
// noise draws each (25 points evenly over the fold, 20 µm Gaussian noise, all five activations
// free, default FitOptions, 100 elements unless --elements): is the reported best minimum's
// cost at most the truth's (the global minimum is found), and does every activation's 95 %
// interval hold the truth, and does it wherever the truth's cost is within the interval's threshold
// (best + 1.92: then every interval must hold it)? Not a timed benchmark: a table on stdout (CSV, one row per draw,
// then one summary row per case), progress on stderr.
//
//   ./bench/fit_study [--draws N (20)] [--elements N (100)] [--threads N (0)] [--case NAME]
//                     [--search reduced|activations (reduced: the default FitOptions; activations:
//                     reduced_search = false, the search in the activations)]
//                     [--draw K (only draw K of each case, 1-based)]
//                     [--observations DIR (each draw's observation as DIR/CASE_DRAW.csv, columns
//                     x1_m,x2_m, for `vfbeam fit --observed`)]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace {

using namespace vfbeam;

struct Case {
  const char* name;
  Activations truth;
};

/// 25 points of the model's half-gap at `a` evenly over the fold's x1 extent, plus noise.
GlottisObservation observe(const CoupledSettings& st, const Activations& a, double sigma, unsigned seed) {
  GlottisObservation o = observe_model(st, a, 0.0, 1.0, 25, sigma);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& x2 : o.x2_m) x2 += noise(rng);
  return o;
}

double truth_cost(const CoupledSettings& st, const GlottisObservation& o, const Activations& a) {
  GlottisMisfit m(st, o, FitParameters{});
  const std::vector<double> p{a.lca, a.ia, a.pca, a.ct, a.ta};
  Eigen::VectorXd r;
  return m.evaluate(p.data(), r, nullptr) ? 0.5 * r.squaredNorm() : NAN;
}

}  // namespace

int main(int argc, char** argv) {
  int draws = 20, elements = 100, threads = 0;
  int only_draw = 0;
  std::string only, search = "reduced", observations;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--draws")) draws = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--elements")) elements = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--case")) only = argv[i + 1];
    else if (!std::strcmp(argv[i], "--search")) search = argv[i + 1];
    else if (!std::strcmp(argv[i], "--draw")) only_draw = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--observations")) observations = argv[i + 1];
  }
  if (search != "reduced" && search != "activations") {
    std::fprintf(stderr, "fit_study: --search reduced|activations\n");
    return 2;
  }
  const Case cases[] = {{"hourglass", {0.6, 0.6, 0, 0, 0.1}},    {"bowed", {0.6, 0.6, 0, 0.3, 0}},
                        {"1_lca_ia_end", {1, 1, 0, 0, 0}},       {"2_ta_end", {0, 0, 0, 0, 1}},
                        {"3_ta_hourglass_end", {0.6, 0.6, 0, 0, 0.3}}, {"4_adductors_end", {0.45, 0.45, 0, 0, 0.7}},
                        {"5_pca_end", {0.45, 0.45, 0.6, 0, 0.7}}};
  CoupledSettings st;
  st.elements = elements;
  FitOptions fo;
  fo.threads = threads;
  fo.reduced_search = search == "reduced";
  std::printf("case,draw,status,best_cost,truth_cost,global_found,in_lca,in_ia,in_pca,in_ct,in_ta,solves,seconds,search,beam_solves,posture_solves,truth_within\n");
  std::vector<std::string> summaries;
  for (std::size_t c = 0; c < std::size(cases); ++c) {
    const Case& k = cases[c];
    if (!only.empty() && only != k.name) continue;
    int found = 0, usable = 0, within = 0, within_missed = 0, ran = 0;
    std::array<int, 5> covered{};
    double seconds = 0, slowest = 0;
    for (int d = 0; d < draws; ++d) {
      if (only_draw > 0 && d + 1 != only_draw) continue;
      ++ran;
      const GlottisObservation o = observe(st, k.truth, 20e-6, static_cast<unsigned>(1000 * c + d + 1));
      if (!observations.empty()) {
        const std::string path = observations + "/" + k.name + "_" + std::to_string(d + 1) + ".csv";
        if (std::FILE* f = std::fopen(path.c_str(), "w")) {
          std::fprintf(f, "x1_m,x2_m\n");
          for (std::size_t i = 0; i < o.x1_m.size(); ++i) std::fprintf(f, "%.17g,%.17g\n", o.x1_m[i], o.x2_m[i]);
          std::fclose(f);
        }
      }
      const auto t0 = std::chrono::steady_clock::now();
      const FitResult r = run_fit(st, o, fo);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      seconds += s;
      slowest = std::max(slowest, s);
      const double truth = truth_cost(st, o, k.truth);
      const bool any = !r.solutions.empty();
      const double best = any ? r.solutions.front().cost : NAN;
      const bool global = any && best <= truth + 1e-9 * std::max(1.0, truth);
      // The truth within the threshold of the best: every profile interval must hold it.
      const bool truth_within = any && truth <= best + kProfileThreshold95;
      within += truth_within ? 1 : 0;
      bool all_in = true;
      usable += any ? 1 : 0;
      found += global ? 1 : 0;
      std::printf("%s,%d,%s,%.9g,%.9g,%d", k.name, d + 1, to_string(r.status), best, truth, global ? 1 : 0);
      for (int m = 0; m < 5; ++m) {
        const ActivationInterval iv = any ? r.solutions.front().intervals[static_cast<std::size_t>(m)] : ActivationInterval{};
        const bool in = any && iv.lower - 1e-9 <= k.truth.muscle(m) && k.truth.muscle(m) <= iv.upper + 1e-9;
        covered[static_cast<std::size_t>(m)] += in ? 1 : 0;
        all_in = all_in && in;
        std::printf(",%d", in ? 1 : 0);
      }
      within_missed += truth_within && !all_in ? 1 : 0;
      std::printf(",%d,%.3f,%s,%d,%d,%d\n", r.evaluations, s, r.search.c_str(), r.beam_solves, r.posture_solves,
                  truth_within ? 1 : 0);
      std::fflush(stdout);
      std::fprintf(stderr, "fit_study: %s draw %d/%d: best %.4g, truth %.4g, %.2f s\n", k.name, d + 1, draws, best,
                   truth, s);
    }
    char line[400];
    std::snprintf(line, sizeof line, "# %s: global minimum found in %d of %d draws (%d with a result); truth in the "
                  "interval lca %d, ia %d, pca %d, ct %d, ta %d of %d; truth within the threshold in %d draws, of which "
                  "an interval missed it in %d; mean %.2f s per fit, slowest %.2f s (%s search)",
                  k.name, found, ran, usable, covered[0], covered[1], covered[2], covered[3], covered[4], ran, within,
                  within_missed, seconds / std::max(ran, 1), slowest, search.c_str());
    summaries.push_back(line);
  }
  for (const std::string& s : summaries) std::printf("%s\n", s.c_str());
  return 0;
}
