#include "vfbeam/solvers/inverse/glottis_fit.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include <boost/math/special_functions/gamma.hpp>

#include "coupled_local_fit.hpp"
#include "drive_intervals.hpp"
#include "drive_search.hpp"
#include "fit_tasks.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"

// The fit's top level (docs/inverse.md §5–§8, §10): the options, the starts (the search in the
// activations, or the reduced search's mapped drive minima, drive_search.cpp), the coupled local
// fits (coupled_local_fit.cpp), the clustering and the description of each minimum (its
// intervals: coupled profiles, or the reduced search's, drive_intervals.cpp).

namespace vfbeam {

void FitOptions::validate() const {
  parameters.validate();
  for (Muscle m : parameters.free_muscles()) {
    const double lo = lower[m], hi = upper[m];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo < 0.0 || hi > 1.0 || !(lo < hi))
      throw InvalidInput(std::string("bounds.") + to_string(m), format_value(lo) + ":" + format_value(hi),
                         "lower:upper with 0 <= lower < upper <= 1");
  }
  require_in_closed("starts", starts, 1, 10000);
  require_in_closed("screening", screening, 1, 100);
  require_in_closed("max_iterations", max_iterations, 1, 10000);
  if (!std::isfinite(cluster_tolerance) || !(cluster_tolerance > 0.0) || cluster_tolerance > 1.0)
    throw InvalidInput("cluster_tolerance", format_value(cluster_tolerance), "(0, 1]");
  require_in_closed("threads", threads, 0, 256);
  require_in_closed("band_points", band_points, 2, 10000);
  require_in_closed("profile_bisections", profile_bisections, 1, 50);
  if (accuracy_m != 0) require_in_closed("accuracy_m", accuracy_m, kMinAccuracy_m, kMaxAccuracy_m);
}

const char* to_string(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::linearised: return "linearised";
    case IntervalMethod::profile: return "profile";
  }
  return "?";
}

std::array<double, 5> halton_point(int i, int dimensions) {
  static constexpr std::array<int, 5> bases{2, 3, 5, 7, 11};
  std::array<double, 5> p{};
  for (int d = 0; d < std::min(dimensions, 5); ++d) {
    const int b = bases[static_cast<std::size_t>(d)];
    double f = 1.0, v = 0.0;
    for (long n = i + 1; n > 0; n /= b) {
      f /= b;
      v += f * static_cast<double>(n % b);
    }
    p[static_cast<std::size_t>(d)] = v;
  }
  return p;
}

namespace {

using namespace fit_detail;

/// χ², its degrees of freedom and probability from the data residuals `rd` and the singular
/// values of their sensitivities (s.identifiability); a warning when the misfit is too large
/// for the stated noise.
void set_goodness_of_fit(FitSolution& s, const Eigen::VectorXd& rd, double noise_m) {
  const std::vector<double> sv = s.identifiability.singular_values();
  const double largest = sv.empty() ? 0.0 : *std::max_element(sv.begin(), sv.end());
  const auto rank = std::count_if(sv.begin(), sv.end(), [&](double v) { return v > kSensitivityRankTolerance * largest; });
  s.chi2 = rd.squaredNorm();
  s.degrees_of_freedom = static_cast<int>(rd.size() - rank);
  if (s.degrees_of_freedom <= 0 || !std::isfinite(s.chi2)) {
    s.chi2_per_dof = s.fit_probability = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double nu = s.degrees_of_freedom;
  s.chi2_per_dof = s.chi2 / nu;
  s.fit_probability = boost::math::gamma_q(0.5 * nu, 0.5 * s.chi2);
  if (s.fit_probability < kFitProbabilityWarning)
    s.warnings.push_back("the misfit is too large for the stated noise: chi2 per degree of freedom " +
                         format_value(s.chi2_per_dof) + " (" + std::to_string(s.degrees_of_freedom) +
                         " degrees of freedom), a probability of " + format_value(s.fit_probability) +
                         " were the noise " + format_value(noise_m) +
                         " m; the usual causes: values in another unit than metres, the columns swapped (x1 is the "
                         "position along the fold, x2 the half-gap), the full width between the folds given for the "
                         "half-gap, or a noise larger than stated");
}

/// What the reduced search's intervals of a described minimum start from: the sensitivities J
/// and residuals r at the minimum, the profile threshold, whether to profile.
struct DeferredIntervals {
  bool described = false;  ///< false: no sensitivities at the minimum (its intervals are the bounds)
  Eigen::MatrixXd J;
  Eigen::VectorXd r;
  double threshold = 0;
  bool profile = false;
};

/// The coupled profile intervals of §7 at the minimum ls with threshold, each end a task on its
/// own copy of the misfit (in a slot of `lane`'s gate, if given).
void coupled_profiles(GlottisMisfit& misfit, const GlottisMisfit& pristine, const LocalSolution& ls, FitSolution& s,
                      double threshold, const FitOptions& o, const GateLane* lane = nullptr) {
  const std::vector<Muscle>& free = misfit.free_muscles();
  const int k = misfit.parameters();
  LocalSolution at = ls;
  at.cost = s.cost;
  std::vector<double> ends(static_cast<std::size_t>(2 * k));
  for_each_task(
      misfit, pristine, thread_count(o), 2 * k,
      [&](int e, GlottisMisfit& own) {
        ends[static_cast<std::size_t>(e)] = profile_end(own, at, e / 2, e % 2 == 0 ? -1 : +1, threshold, o, o.profile_bisections);
      },
      lane);
  for (int j = 0; j < k; ++j)
    s.intervals[free[static_cast<std::size_t>(j)]] = {ends[static_cast<std::size_t>(2 * j)], ends[static_cast<std::size_t>(2 * j + 1)]};
  s.interval_method = IntervalMethod::profile;
}

/// The warnings that close a description: activations on a bound (which say how their interval
/// was found), then the solution's own.
void add_closing_warnings(FitSolution& s, const std::vector<Muscle>& free) {
  for (Muscle m : free)
    if (s.at_bound[m])
      s.warnings.push_back(std::string("a_") + to_string(m) + " sits on a bound: its interval ends there (" +
                           (s.interval_method == IntervalMethod::profile ? "the profile likelihood's" : "the linearised one, clipped") + ")");
  for (const std::string& w : s.solution.warnings()) s.warnings.push_back(w);
}

/// The reported minimum at p: residuals, sensitivities, identifiability, intervals, band. With
/// `later` (the reduced search) the intervals are left linearised and what their profiles start
/// from is stored there, and the closing warnings are left to add_closing_warnings.
FitSolution describe(GlottisMisfit& misfit, const GlottisMisfit& pristine, const LocalSolution& ls, int starts,
                     const FitOptions& o, double best_cost, bool best, bool profiles, DeferredIntervals* later = nullptr) {
  FitSolution s;
  const std::vector<Muscle>& free = misfit.free_muscles();
  const int k = misfit.parameters();
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  s.activations = misfit.activations(ls.p.data());
  s.starts = starts;
  if (!misfit.evaluate(ls.p.data(), r, &J)) {
    // No sensitivities: the intervals are the bounds, the rest from the point solve if any.
    s.cost = ls.cost;
    s.rms_m = std::numeric_limits<double>::quiet_NaN();
    for (Muscle m : kMuscles) {
      const double v = s.activations[m];
      s.intervals[m] = s.linearised_intervals[m] =
          o.parameters.free[m] ? ActivationInterval{o.lower[m], o.upper[m]} : ActivationInterval{v, v};
    }
    if (misfit.evaluate(ls.p.data(), r, nullptr)) {
      s.solution = misfit.solution();
      s.pattern = s.solution.shape.pattern;
      s.cost = 0.5 * r.squaredNorm();
      s.rms_m = misfit.rms_m(r);
    }
    s.warnings.push_back("the sensitivities could not be evaluated at this minimum: its intervals are the bounds");
    return s;
  }
  s.solution = misfit.solution();
  s.solution.shape.discretisation_error_m = discretisation_error_m(misfit.settings(), s.solution.load, s.solution.beam.u);
  s.cost = 0.5 * r.squaredNorm();
  s.rms_m = misfit.rms_m(r);
  s.pattern = s.solution.shape.pattern;
  s.identifiability = analyse_identifiability(J.topRows(misfit.data_residuals()), free);
  set_goodness_of_fit(s, r.head(misfit.data_residuals()), misfit.observation().noise_m);
  const Eigen::MatrixXd C = linearised_covariance(J);
  for (int m = 0; m < 5; ++m) {  // a fixed muscle's intervals are its value
    const double v = s.activations.muscle(m);
    s.linearised_intervals[static_cast<std::size_t>(m)] = {v, v};
  }
  for (int j = 0; j < k; ++j) {
    const Muscle m = free[static_cast<std::size_t>(j)];
    const double v = ls.p[static_cast<std::size_t>(j)], hw = kNormalQuantile95 * std::sqrt(C(j, j));
    s.linearised_intervals[m] = std::isfinite(hw) ? ActivationInterval{std::max(o.lower[m], v - hw), std::min(o.upper[m], v + hw)}
                                                  : ActivationInterval{o.lower[m], o.upper[m]};
    s.at_bound[m] = v - o.lower[m] < 1e-6 || o.upper[m] - v < 1e-6;
  }
  s.intervals = s.linearised_intervals;
  const double threshold = std::min(best_cost, s.cost) + kProfileThreshold95;
  const bool profile = o.profile_intervals && profiles && (best || s.cost <= threshold);
  if (later) {
    // the reduced search's profiles and family (docs/inverse.md §10), after every description
    *later = DeferredIntervals{true, J, r, threshold, profile};
  } else if (profile) {
    coupled_profiles(misfit, pristine, ls, s, threshold, o);  // (on copies: misfit is still at the minimum)
  }
  // The band along the fitted fold.
  const double end = misfit.fold_end_x1_m();
  s.band_x1_m.resize(static_cast<std::size_t>(o.band_points));
  for (int i = 0; i < o.band_points; ++i) s.band_x1_m[static_cast<std::size_t>(i)] = end * i / (o.band_points - 1);
  Eigen::VectorXd gap;
  Eigen::MatrixXd D;
  misfit.half_gaps(s.band_x1_m, gap, D);
  s.band_gap_m.assign(gap.data(), gap.data() + gap.size());
  s.band_sigma_m.resize(s.band_x1_m.size());
  // The predicted half-gap's variance g C⁺ gᵀ: the undetermined directions do not move the
  // shape (g is orthogonal to them), so the pseudo-inverse's covariance is the one that counts.
  const Eigen::MatrixXd Cd = determined_covariance(J, kSensitivityRankTolerance);
  for (Eigen::Index i = 0; i < gap.size(); ++i) {
    const double var = D.row(i) * Cd * D.row(i).transpose();
    s.band_sigma_m[static_cast<std::size_t>(i)] = std::isfinite(var) && var >= 0 ? std::sqrt(var) : NAN;
  }
  // Points well past the fitted fold's end (2 % of its length: more than where a fit's end
  // lands when the observation ends at the vocal process) are compared with its tangent.
  const auto beyond = std::count_if(misfit.observation().x1_m.begin(), misfit.observation().x1_m.end(),
                                    [&](double x1) { return x1 > 1.02 * end; });
  if (beyond > 0)
    s.warnings.push_back(std::to_string(beyond) + " observed points lie more than 2 % of the fold's length posterior to "
                         "the fitted fold's vocal process (x1 = " + format_value(end) +
                         " m); they are compared with the fold's end tangent, extended");
  if (!later) add_closing_warnings(s, free);
  return s;
}

/// The fit on the mesh of `settings` (run_fit without FitOptions::accuracy_m).
FitResult fit_on_mesh(const CoupledSettings& settings, const GlottisObservation& observation, const FitOptions& options,
                      const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  GlottisMisfit main_misfit(settings, observation, options.parameters);  // validates the rest
  // The stop: asked for by the progress callback (its false) or by options.should_stop. The
  // copies that run the starts, the screening and the profiles refuse new solves once it is;
  // the main misfit, which describes the minima found, does not.
  auto stopped = std::make_shared<std::atomic<bool>>(false);
  std::function<bool()> user_stop = options.should_stop;
  auto stop_requested = [stopped, user_stop] {
    if (stopped->load()) return true;
    if (user_stop && user_stop()) stopped->store(true);
    return stopped->load();
  };
  GlottisMisfit pristine(main_misfit);  // has solved nothing: each task starts from it
  pristine.set_stop(stop_requested);
  // An observed x1 beyond the longest fold the bounds allow is bad input: the fold's end at the
  // corners of the box (the strain is monotone in each activation there), with 2 % margin.
  if (!observation.x1_m.empty()) {
    const int corners = 1 << static_cast<int>(options.parameters.free_muscles().size());
    std::vector<double> end(static_cast<std::size_t>(corners), 0.0);
    const std::vector<Muscle> fm = options.parameters.free_muscles();
    for_each_task(main_misfit, pristine, thread_count(options), corners, [&](int c, GlottisMisfit& own) {
      std::vector<double> p;
      for (std::size_t j = 0; j < fm.size(); ++j) {
        const Muscle m = fm[j];
        p.push_back((c >> j) & 1 ? options.upper[m] : options.lower[m]);
      }
      Eigen::VectorXd r;
      if (own.evaluate(p.data(), r, nullptr)) end[static_cast<std::size_t>(c)] = own.fold_end_x1_m();
    });
    const double longest = *std::max_element(end.begin(), end.end());
    for (std::size_t i = 0; i < observation.x1_m.size(); ++i)
      if (longest > 0 && observation.x1_m[i] > 1.02 * longest) {
        std::string field = "x1_m[";
        field += std::to_string(i);
        field += ']';
        throw InvalidInput(field, format_value(observation.x1_m[i]),
                           "[0, " + format_value(1.02 * longest) +
                               "] m (the fold's posterior end at its longest within the bounds, with 2 % margin)");
      }
  }
  FitResult result;
  result.free_muscles = main_misfit.free_muscles();
  const std::vector<Muscle>& free = result.free_muscles;
  const int k = static_cast<int>(free.size());

  std::atomic<bool>& stop = *stopped;  // progress returned false, or should_stop true
  // The reduced search where it applies (docs/inverse.md §10), else the one in the activations.
  std::string note;
  if (!options.reduced_search) note = "the reduced search was switched off (FitOptions::reduced_search)";
  else if (settings.coupling != Coupling::one_way)
    note = "two-way coupling: the fold's load moves the posture, so the shape is not a function of (strain, theta_g, a_ta) alone";
  else if (k != 5) note = "fixed muscles: the reduced search needs all five activations free";
  else if (std::any_of(options.parameters.priors.begin(), options.parameters.priors.end(), [](const auto& p) { return p.has_value(); }))
    note = "priors on activations: the cost is not a function of the drive alone";
  PostureCounts posture_solves;  // the maps' (their relaxations as well)
  DriveBox drive_box;
  std::vector<std::vector<double>> starts;
  if (note.empty()) {
    starts = drive_search(main_misfit, pristine, settings, options, result, stop, posture_solves, drive_box, progress);
    if (starts.empty() && !stop) note = "the reduced search found no reachable drive with a usable beam solve";
  }
  const bool reduced = note.empty();
  result.search = reduced ? "reduced" : "activations";
  result.search_note = note;
  // Candidates: Halton points in the box; with screening, `screening` per start, of which the
  // starts are the lowest-cost ones that lie apart (∞-distance ≥ 0.1 of the box; the rest by cost).
  const int candidates = reduced ? 0 : options.starts * options.screening;
  std::vector<std::vector<double>> points(static_cast<std::size_t>(candidates));
  for (int i = 0; i < candidates; ++i) {
    const std::array<double, 5> h = halton_point(i, k);
    for (int j = 0; j < k; ++j) {
      const Muscle m = free[static_cast<std::size_t>(j)];
      points[static_cast<std::size_t>(i)].push_back(options.lower[m] + h[static_cast<std::size_t>(j)] * (options.upper[m] - options.lower[m]));
    }
  }
  if (reduced) {
    // starts: the drive's minima mapped to activations
  } else if (options.screening == 1 || options.starts >= candidates) {
    starts = points;
  } else {
    std::vector<double> cost(points.size(), std::numeric_limits<double>::infinity());
    std::mutex screen_mutex;
    for_each_task(main_misfit, pristine, thread_count(options), candidates, [&](int i, GlottisMisfit& own) {
      if (stop) return;
      if (progress && i % 256 == 0) {  // a line now and then, and the chance to stop
        std::lock_guard<std::mutex> lock(screen_mutex);
        if (!progress(Progress{static_cast<std::size_t>(i), static_cast<std::size_t>(candidates), std::nan(""),
                               "screening candidate starts: " + std::to_string(i) + "/" + std::to_string(candidates)}))
          stop = true;
      }
      Eigen::VectorXd r;
      if (own.evaluate(points[static_cast<std::size_t>(i)].data(), r, nullptr)) cost[static_cast<std::size_t>(i)] = 0.5 * r.squaredNorm();
    });
    std::vector<int> by_cost(points.size());
    for (std::size_t i = 0; i < by_cost.size(); ++i) by_cost[i] = static_cast<int>(i);
    std::stable_sort(by_cost.begin(), by_cost.end(), [&](int a, int b) { return cost[static_cast<std::size_t>(a)] < cost[static_cast<std::size_t>(b)]; });
    std::vector<bool> taken(points.size(), false);
    for (int i : by_cost) {
      if (static_cast<int>(starts.size()) == options.starts) break;
      const std::vector<double>& c = points[static_cast<std::size_t>(i)];
      auto distance = [&](const std::vector<double>& q) {  // ∞-norm in units of the box
        double d = 0;
        for (int j = 0; j < k; ++j) {
          const Muscle m = free[static_cast<std::size_t>(j)];
          d = std::max(d, std::abs(q[static_cast<std::size_t>(j)] - c[static_cast<std::size_t>(j)]) / (options.upper[m] - options.lower[m]));
        }
        return d;
      };
      if (std::any_of(starts.begin(), starts.end(), [&](const std::vector<double>& q) { return distance(q) < 0.1; })) continue;
      starts.push_back(points[static_cast<std::size_t>(i)]);
      taken[static_cast<std::size_t>(i)] = true;
    }
    for (int i : by_cost)
      if (static_cast<int>(starts.size()) < options.starts && !taken[static_cast<std::size_t>(i)]) starts.push_back(points[static_cast<std::size_t>(i)]);
  }
  result.screening_evaluations = main_misfit.point_solves();

  std::vector<LocalSolution> local(starts.size());
  std::vector<bool> ran(starts.size(), false);
  std::mutex mutex;
  int done = 0;
  const int n_starts = static_cast<int>(starts.size());
  for_each_task(main_misfit, pristine, thread_count(options), n_starts, [&](int i, GlottisMisfit& own) {
    if (stop) return;
    LocalSolution s = local_fit(own, starts[static_cast<std::size_t>(i)], options);
    std::lock_guard<std::mutex> lock(mutex);
    local[static_cast<std::size_t>(i)] = std::move(s);
    ran[static_cast<std::size_t>(i)] = true;
    ++done;
    if (progress) {
      const LocalSolution& l = local[static_cast<std::size_t>(i)];
      const std::string line = "start " + std::to_string(done) + "/" + std::to_string(n_starts) +
                               (reduced ? " (a drive minimum, polished)" : "") + ": " +
                               (l.converged ? "converged" : "not converged") + ", cost " + format_value(l.cost) + " (" + l.message + ")";
      if (!progress(Progress{static_cast<std::size_t>(done), static_cast<std::size_t>(n_starts), std::nan(""), line})) stop = true;
    }
  });

  // Stopped in the reduced search: its minima so far are described where they were mapped, one
  // point solve each (no polish).
  int mapped_after_stop = 0;
  if (reduced && stop)
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (ran[i]) continue;
      LocalSolution l;
      l.p = starts[i];
      Eigen::VectorXd r;
      ++mapped_after_stop;
      if (main_misfit.evaluate(l.p.data(), r, nullptr)) {
        l.cost = 0.5 * r.squaredNorm();
        l.r = r.head(main_misfit.data_residuals());
      }
      l.message = "stopped: the reduced search's minimum as mapped, not polished";
      local[i] = std::move(l);
      ran[i] = true;
    }
  // Cluster the local solutions, lowest cost first.
  std::vector<int> order;
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (!ran[i]) continue;
    ++result.starts;
    if (local[i].converged) ++result.starts_converged;
    if (std::isfinite(local[i].cost)) order.push_back(static_cast<int>(i));
  }
  const bool any_converged = result.starts_converged > 0;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return local[static_cast<std::size_t>(a)].cost < local[static_cast<std::size_t>(b)].cost; });
  constexpr double kSameFit = 0.01;  // RMS difference of the data residuals [σ]
  std::vector<int> reps, counts;
  std::vector<std::vector<ActivationInterval>> families;
  for (int i : order) {
    const LocalSolution& l = local[static_cast<std::size_t>(i)];
    if (any_converged && !l.converged) continue;
    bool merged = false;
    for (std::size_t c = 0; c < reps.size() && !merged; ++c) {
      const LocalSolution& r = local[static_cast<std::size_t>(reps[c])];
      double d = 0;
      for (int j = 0; j < k; ++j) d = std::max(d, std::abs(l.p[static_cast<std::size_t>(j)] - r.p[static_cast<std::size_t>(j)]));
      // The same minimum, or one that explains the observation alike (the same fitted
      // residuals: a valley of undetermined combinations).
      const bool same_fit = l.r.size() > 0 && l.r.size() == r.r.size() &&
                            (l.r - r.r).norm() <= kSameFit * std::sqrt(static_cast<double>(l.r.size()));
      if (d <= options.cluster_tolerance || same_fit) {
        for (int j = 0; j < k; ++j) {
          auto& f = families[c][static_cast<std::size_t>(j)];
          f.lower = std::min(f.lower, l.p[static_cast<std::size_t>(j)]);
          f.upper = std::max(f.upper, l.p[static_cast<std::size_t>(j)]);
        }
        ++counts[c];
        merged = true;
      }
    }
    if (!merged) {
      reps.push_back(i);
      counts.push_back(1);
      std::vector<ActivationInterval> f;
      for (int j = 0; j < k; ++j) f.push_back({l.p[static_cast<std::size_t>(j)], l.p[static_cast<std::size_t>(j)]});
      families.push_back(f);
    }
  }
  const int start_solves = main_misfit.point_solves();
  EndCheckCounts end_checks;
  // The union of the profile intervals described so far (the reduced search): a later minimum's
  // ends within it are not checked (they cannot widen the best's union).
  std::array<ActivationInterval, 5> reach{};
  bool have_reach = false;
  // After its intervals, each minimum's family is united with the extent of the local fits
  // merged into it, its profile intervals with its family, and the reach with its intervals.
  auto finish = [&](std::size_t c, FitSolution& s, bool drive_family) {
    if (!drive_family)
      for (int m = 0; m < 5; ++m) s.family[static_cast<std::size_t>(m)] = {s.activations.muscle(m), s.activations.muscle(m)};
    for (int j = 0; j < k; ++j) {  // with the level set's extent (reduced search), the union
      auto& f = s.family[free[static_cast<std::size_t>(j)]];
      f.lower = std::min(f.lower, families[c][static_cast<std::size_t>(j)].lower);
      f.upper = std::max(f.upper, families[c][static_cast<std::size_t>(j)].upper);
    }
    // Every member of the family (the minimum's cost to kFamilyCost) lies within the threshold:
    // the profile intervals hold it.
    if (s.interval_method == IntervalMethod::profile)
      for (std::size_t m = 0; m < 5; ++m) {
        s.intervals[m].lower = std::min(s.intervals[m].lower, s.family[m].lower);
        s.intervals[m].upper = std::max(s.intervals[m].upper, s.family[m].upper);
      }
    if (reduced && s.interval_method == IntervalMethod::profile) {
      for (std::size_t m = 0; m < 5; ++m) {
        reach[m].lower = have_reach ? std::min(reach[m].lower, s.intervals[m].lower) : s.intervals[m].lower;
        reach[m].upper = have_reach ? std::max(reach[m].upper, s.intervals[m].upper) : s.intervals[m].upper;
      }
      have_reach = true;
    }
  };
  const double best_cost = reps.empty() ? 0.0 : local[static_cast<std::size_t>(reps.front())].cost;
  if (!reduced) {
    for (std::size_t c = 0; c < reps.size(); ++c) {
      FitSolution s = describe(main_misfit, pristine, local[static_cast<std::size_t>(reps[c])], counts[c], options, best_cost,
                               c == 0, !stop);
      finish(c, s, false);
      result.solutions.push_back(std::move(s));
    }
  } else {
    // The point solves at the minima, in order on the main misfit (each warm-started from the
    // one before); then their intervals, all minima at once on the fit's threads (tasks of
    // fixed size on fresh copies: the result is that of one minimum after the other), each
    // minimum's checks waiting for the minima before it (they read the reach).
    std::vector<FitSolution> described(reps.size());
    std::vector<DeferredIntervals> later(reps.size());
    for (std::size_t c = 0; c < reps.size(); ++c)
      described[c] = describe(main_misfit, pristine, local[static_cast<std::size_t>(reps[c])], counts[c], options, best_cost,
                              c == 0, !stop, &later[c]);
    TaskGate gate(thread_count(options));
    Turns turns;
    std::vector<EndCheckCounts> checks_of(reps.size());
    std::mutex error_mutex;
    std::exception_ptr error;
    std::vector<std::thread> describers;
    for (std::size_t c = 0; c < reps.size(); ++c)
      describers.emplace_back([&, c] {
        const int turn = static_cast<int>(c);
        const GateLane lane{&gate, turn};
        try {
          FitSolution& s = described[c];
          const DeferredIntervals& d = later[c];
          // Once stopped, the intervals are the linearised ones (the profiles take most of a fit).
          const bool profile = d.profile && !stop;
          bool drive_family = false;
          if (d.described) {
            // The extent of the local fits merged into this minimum (the reduced search frees all five).
            std::array<ActivationInterval, 5> merged{};
            if (k == 5)
              for (std::size_t j = 0; j < 5; ++j) merged[j] = families[c][j];
            const ReachWhenReady reach_when_ready = [&]() -> const std::array<ActivationInterval, 5>* {
              turns.wait_for(turn);
              return have_reach ? &reach : nullptr;
            };
            drive_family = drive_intervals(main_misfit, pristine, settings, options, drive_box, s, d.J, d.r, d.threshold,
                                           profile, posture_solves, checks_of[c], reach_when_ready,
                                           k == 5 ? &merged : nullptr, &lane);
            if (!drive_family && profile)
              coupled_profiles(main_misfit, pristine, local[static_cast<std::size_t>(reps[c])], s, d.threshold, options, &lane);
            add_closing_warnings(s, free);
          }
          turns.wait_for(turn);
          finish(c, s, drive_family);
        } catch (...) {
          turns.wait_for(turn);  // (first: the error of the lowest minimum is the one rethrown)
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
        turns.end(turn);
      });
    for (std::thread& t : describers) t.join();
    if (error) std::rethrow_exception(error);
    for (std::size_t c = 0; c < reps.size(); ++c) {
      end_checks.checked += checks_of[c].checked;
      end_checks.moved += checks_of[c].moved;
      end_checks.fits += checks_of[c].fits;
      result.solutions.push_back(std::move(described[c]));
    }
  }
  if (progress && !stop && end_checks.checked > 0 &&
      !progress(Progress{static_cast<std::size_t>(end_checks.checked), static_cast<std::size_t>(end_checks.checked), std::nan(""),
                         "interval ends checked by coupled constrained fits: " + std::to_string(end_checks.checked) + ", " +
                             std::to_string(end_checks.moved) + " moved (" + std::to_string(end_checks.fits) + " fits)"}))
    stop = true;
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const FitSolution& a, const FitSolution& b) { return a.cost < b.cost; });
  // The 95 % set {cost ≤ best + 1.92} may hold several minima: the best's intervals are the
  // union of their profile intervals, and it says so.
  if (result.solutions.size() > 1 && result.solutions.front().interval_method == IntervalMethod::profile) {
    FitSolution& b = result.solutions.front();
    int others = 0;
    std::string which;
    for (std::size_t i = 1; i < result.solutions.size(); ++i) {
      const FitSolution& o = result.solutions[i];
      if (o.interval_method != IntervalMethod::profile || o.cost > b.cost + kProfileThreshold95) continue;
      ++others;
      which += (which.empty() ? "" : "; ") + std::string("#") + std::to_string(i + 1) + " (cost " + format_value(o.cost) +
               ", " + to_string(o.pattern) + ")";
      for (Muscle m : free) {
        auto& iv = b.intervals[m];
        iv.lower = std::min(iv.lower, o.intervals[m].lower);
        iv.upper = std::max(iv.upper, o.intervals[m].upper);
      }
    }
    if (others > 0)
      b.warnings.push_back(std::to_string(others) + " other minim" + (others == 1 ? "um lies" : "a lie") +
                           " within the 95 % threshold (cost + 1.92) of this one: " + which +
                           "; the intervals are the union of their profiles, and the identifiability is local to each");
  }

  result.evaluations = main_misfit.point_solves();
  result.beam_solves = main_misfit.beam_solves();
  result.posture_solves = posture_solves.solves;
  result.posture_relaxations = posture_solves.relaxations + main_misfit.posture_relaxations();
  result.interval_ends_checked = end_checks.checked;
  result.interval_ends_moved = end_checks.moved;
  result.interval_check_fits = end_checks.fits;
  result.interval_evaluations = result.evaluations - start_solves;
  result.sensitivity_evaluations = main_misfit.sensitivity_evaluations();
  result.solve_seconds = main_misfit.solve_seconds();
  result.sensitivity_seconds = main_misfit.sensitivity_seconds();
  // Once stopped, the solves of the running tasks and those describing the minima found.
  result.evaluations_after_stop = main_misfit.solves_after_stop() + (stop ? result.interval_evaluations + mapped_after_stop : 0);
  if (stop) {
    result.status = SolverStatus::interrupted;
    result.message = "stopped after " + std::to_string(result.starts) + " of " + std::to_string(n_starts) + " starts";
  } else if (any_converged) {
    result.status = SolverStatus::converged;
    result.message = std::to_string(result.starts_converged) + " of " + std::to_string(result.starts) +
                     " starts converged to " + std::to_string(result.solutions.size()) + " distinct minim" +
                     (result.solutions.size() == 1 ? "um" : "a");
  } else {
    result.status = SolverStatus::max_iterations;
    result.message = "no start converged (" + std::to_string(result.starts) + " starts); " +
                     (result.solutions.empty() ? "no usable point" : "the best points reached are reported") +
                     (order.empty() ? "" : ": " + local[static_cast<std::size_t>(order.front())].message);
  }
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace

FitResult run_fit(const CoupledSettings& settings, const GlottisObservation& observation, const FitOptions& options,
                  const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  CoupledSettings s = settings;
  for (int runs = 1;; ++runs) {
    FitResult r = fit_on_mesh(s, observation, options, progress);
    r.fit_runs = runs;
    r.elements = s.elements;
    double worst_m = r.solutions.empty() ? NAN : 0.0;
    for (const FitSolution& sol : r.solutions)
      worst_m = std::isnan(sol.solution.shape.discretisation_error_m) ? NAN
                                                                       : std::max(worst_m, sol.solution.shape.discretisation_error_m);
    r.discretisation_error_m = worst_m;
    if (options.accuracy_m == 0 || r.status != SolverStatus::converged || !(worst_m > options.accuracy_m)) {
      r.seconds = seconds_since(t0);
      return r;
    }
    const int next = elements_for_accuracy(options.accuracy_m, s.elements, worst_m, s.beam.theory);
    if (next <= s.elements) {  // the finest mesh already: the best solution says how far it is
      r.solutions.front().warnings.push_back("the discretisation error's estimate " + format_value(worst_m) +
                                             " m is above the accuracy asked for, " + format_value(options.accuracy_m) +
                                             " m, on " + std::to_string(s.elements) + " elements");
      r.seconds = seconds_since(t0);
      return r;
    }
    if (progress && !progress(Progress{static_cast<std::size_t>(runs), 0, std::nan(""),
                                       "discretisation error " + format_value(worst_m) + " m is above the accuracy asked for, " +
                                           format_value(options.accuracy_m) + " m, on " + std::to_string(s.elements) +
                                           " elements: fitting again on " + std::to_string(next)})) {
      r.seconds = seconds_since(t0);
      return r;
    }
    s.elements = next;
  }
}

}  // namespace vfbeam
