// _vfbeam: the extension module under the Python package vfbeam. It only converts: Python
// values into the library's options structs, the library's results (JSON summaries, result
// tables, Eigen columns) into dicts and numpy arrays, and the library's errors into Python
// exceptions. The keyword handling and the result classes are in vfbeam/__init__.py.
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <future>
#include <limits>
#include <mutex>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "vfbeam/io/fit_summary.hpp"
#include "vfbeam/io/observation_json.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"
#include "vfbeam/io/option_names.hpp"
#include "vfbeam/io/phonation_json.hpp"
#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/vfbeam.hpp"
#include "vfbeam/version.hpp"

namespace py = pybind11;
using namespace vfbeam;
using nlohmann::json;

namespace {

// ---- JSON <-> Python ---------------------------------------------------------------------

py::object to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(j.get<double>());
    case json::value_t::string: return py::str(j.get<std::string>());
    case json::value_t::array: {
      py::list l;
      for (const json& e : j) l.append(to_python(e));
      return l;
    }
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    default: return py::none();
  }
}

// ---- options -----------------------------------------------------------------------------

/// The options a Python call passes, by the library's field names (the Python layer has
/// mapped its keyword arguments onto them and checked their types).
struct CallOptions {
  const py::dict& d;
  bool has(const char* key) const { return d.contains(key) && !d[key].is_none(); }
  double number(const char* key) const { return d[key].cast<double>(); }
  int integer(const char* key) const { return d[key].cast<int>(); }
  std::string text(const char* key) const { return d[key].cast<std::string>(); }
};

template <class E>
E choice(const std::string& field, const std::string& value, const std::map<std::string, E>& allowed) {
  const auto it = allowed.find(value);
  if (it != allowed.end()) return it->second;
  std::string names;
  for (const auto& [k, v] : allowed) names += (names.empty() ? "" : " | ") + k;
  throw InvalidInput(field, "'" + value + "' is not one of " + names);
}

/// The parameter file given as `params`, read once per call: JSON text (from a dict) or a
/// file path; none without it.
std::optional<ParameterFile> parameter_file_of(const CallOptions& o) {
  if (o.has("params_json")) return parse_parameter_file(o.text("params_json"));
  if (o.has("params_path")) return load_parameter_file(o.text("params_path"));
  return std::nullopt;
}

/// The posture model options, set name and parameter-file overrides.
void apply_posture_options(const CallOptions& o, const std::optional<ParameterFile>& file, std::string& set,
                           PostureOverrides& overrides, PostureModelOptions& model) {
  if (o.has("set")) set = o.text("set");
  if (file) {
    overrides = file->posture;
    set = posture_set_with_file(*file, set, o.has("set"));
  }
  posture_parameter_set(set);
  if (o.has("collision"))
    model.collision = choice<bool>("collision", o.text("collision"), {{"on", true}, {"off", false}});
  if (o.has("collision_search"))
    model.search = choice<CollisionSearch>("collision_search", o.text("collision_search"),
                                           {{"original", CollisionSearch::original},
                                            {"closed-form", CollisionSearch::closed_form}});
}

/// The beam options; the posture set and overrides are those of the parameter file and `set`
/// (for theta0 = 'posture').
void apply_beam_options(const CallOptions& o, const std::optional<ParameterFile>& file, const std::string& set,
                        const PostureOverrides& overrides, BeamParameters& params, int& elements,
                        AnteriorCondition& anterior, PatternOptions& pattern, BeamSolverOptions& solver) {
  if (file) params = file->beam;
  if (o.has("elements")) elements = o.integer("elements");  // its range: the library's validation
  if (o.has("anterior"))
    anterior = choice<AnteriorCondition>("anterior", o.text("anterior"),
                                         {{"full", AnteriorCondition::full}, {"simplified", AnteriorCondition::simplified}});
  if (o.has("closure_threshold")) pattern.closure_threshold_m = o.number("closure_threshold");
  if (o.has("theta0_posture")) params.theta0_rad = posture_rest_theta_g(set, overrides);
  if (o.has("theta0")) params.theta0_rad = o.number("theta0");
  if (o.has("foundation")) params.foundation_N_per_m2 = o.number("foundation");
  if (o.has("posterior_spring")) params.K_p_N_m_per_rad = o.number("posterior_spring");
  if (o.has("beam_theory")) params.theory = beam_theory_from_string("theory", o.text("beam_theory"));
  if (o.has("poisson")) params.poisson = o.number("poisson");
  if (o.has("shear_correction")) params.shear_correction = o.number("shear_correction");
  params.validate();
  if (o.has("max_newton_iterations")) solver.max_newton_iterations = o.integer("max_newton_iterations");
  if (o.has("tolerance")) solver.relative_residual_tol = o.number("tolerance");
}

CoupledSettings coupled_settings(const py::dict& d) {
  const CallOptions o{d};
  const std::optional<ParameterFile> file = parameter_file_of(o);
  CoupledSettings c;
  apply_posture_options(o, file, c.set, c.posture_overrides, c.posture);
  apply_beam_options(o, file, c.set, c.posture_overrides, c.beam, c.elements, c.anterior, c.pattern, c.beam_solver);
  if (o.has("coupling"))
    c.coupling = choice<Coupling>("coupling", o.text("coupling"), {{"one-way", Coupling::one_way}, {"two-way", Coupling::two_way}});
  c.validate();
  return c;
}

Activations activations_of(const std::array<double, 5>& a) { return {a[0], a[1], a[2], a[3], a[4]}; }

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The activation vectors of an (N, 5) array in the order lca, ia, pca, ct, ta.
std::vector<Activations> activation_rows(const Rows& rows) {
  if (rows.ndim() != 2 || rows.shape(1) != 5)
    throw InvalidInput("activations", "must be an (N, 5) array in the order lca, ia, pca, ct, ta");
  std::vector<Activations> acts(static_cast<std::size_t>(rows.shape(0)));
  const auto r = rows.unchecked<2>();
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) acts[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2), r(i, 3), r(i, 4)};
  return acts;
}

// ---- results -----------------------------------------------------------------------------

/// The nodal fields as one (8, n) float64 array, rows x, w, dw, d2w, Mc, q, x1, x2 (the
/// package hands out the rows as views).
py::array_t<double> nodal_columns(const NodalFields& n) {
  const py::ssize_t size = n.size();
  py::array_t<double> a({py::ssize_t{8}, size});
  double* out = a.mutable_data();
  const Eigen::VectorXd* rows[] = {&n.x_m, &n.w_m, &n.dw, &n.d2w_per_m, &n.Mc_N_m, &n.q_N_per_m, &n.x1_m, &n.x2_m};
  for (int r = 0; r < 8; ++r) std::copy(rows[r]->data(), rows[r]->data() + size, out + r * size);
  return a;
}

/// A JSON summary held in C++ and converted key by key when read (a summary has some 80
/// values, most of which a script never reads).
struct Summary {
  json value;
  py::object get(const std::string& key) const {
    const auto it = value.find(key);
    if (it == value.end()) throw py::key_error(key);
    return it->is_object() ? py::cast(Summary{*it}) : to_python(*it);
  }
  bool contains(const std::string& key) const { return value.contains(key); }
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (auto it = value.begin(); it != value.end(); ++it) k.push_back(it.key());
    return k;
  }
};

py::dict table_columns(const ResultTable& t) {
  py::dict d;
  for (const TableColumn& c : t.columns) {
    switch (c.kind) {
      case TableColumn::Kind::number: d[py::str(c.name)] = py::array_t<double>(static_cast<py::ssize_t>(c.numbers.size()), c.numbers.data()); break;
      case TableColumn::Kind::integer: d[py::str(c.name)] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(c.integers.size()), c.integers.data()); break;
      case TableColumn::Kind::text: {  // an object array of str, as pandas keeps text
        py::list l;
        for (const std::string& s : c.text) l.append(py::str(s));
        d[py::str(c.name)] = py::module_::import("numpy").attr("array")(l, py::arg("dtype") = "O");
        break;
      }
    }
  }
  return d;
}

/// Runs `job` on another thread while this one, without the GIL, checks every 20 ms for a
/// signal (Ctrl-C): then `stop` is set, and the job (whose progress callback reads it) stops at
/// its next checkpoint; its result is returned with `interrupted` set (the pending
/// KeyboardInterrupt cleared: the caller raises one, with or without the result).
template <class R>
R run_keeping_on_interrupt(const std::function<R(const std::atomic<bool>& stop)>& job, bool& interrupted) {
  std::atomic<bool> stop{false};
  std::packaged_task<R()> task([&] { return job(stop); });
  std::future<R> result = task.get_future();
  interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (result.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Clear();
        interrupted = true;
        stop = true;
        py::gil_scoped_release again;
        result.wait();
        break;
      }
    }
    worker.join();
  }
  return result.get();
}

/// Runs `job` on a worker thread with the GIL released; a Ctrl-C meanwhile sets `stop` (which
/// the job passes on as its progress callback's answer), waits for the job to end, and raises
/// KeyboardInterrupt instead of returning its result.
template <class R>
R run_interruptible(const std::function<R(const std::atomic<bool>& stop)>& job) {
  bool interrupted = false;
  R r = run_keeping_on_interrupt<R>(job, interrupted);
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return r;
}

// ---- the calls ---------------------------------------------------------------------------

py::tuple beam_call(double strain, double theta_g, double a_ta, const py::dict& d) {
  const CallOptions o{d};
  BeamOptions in;
  in.load = {strain, theta_g, a_ta};
  std::string set = CoupledSettings{}.set;
  PostureOverrides overrides;
  PostureModelOptions unused;
  const std::optional<ParameterFile> file = parameter_file_of(o);
  apply_posture_options(o, file, set, overrides, unused);
  apply_beam_options(o, file, set, overrides, in.params, in.elements, in.anterior, in.pattern, in.solver);
  BeamResult out;
  {
    py::gil_scoped_release release;
    out = run_beam(in);
  }
  return py::make_tuple(Summary{beam_summary_json(in, out)}, nodal_columns(out.solution.nodes));
}

py::tuple posture_call(const std::array<double, 5>& a, const py::dict& d) {
  const CallOptions o{d};
  PostureOptions in;
  in.activations = activations_of(a);
  apply_posture_options(o, parameter_file_of(o), in.set, in.overrides, in.model);
  if (o.has("method"))
    in.method = choice<PostureMethod>("method", o.text("method"),
                                      {{"static", PostureMethod::static_solve},
                                       {"dynamic", PostureMethod::dynamic},
                                       {"fixed-step", PostureMethod::fixed_step}});
  if (o.has("fs")) in.fs_hz = o.number("fs");
  if (o.has("duration")) in.duration_s = o.number("duration");
  if (o.has("trajectory_interval")) {
    if (in.method == PostureMethod::static_solve)
      throw InvalidInput("trajectory_interval", "needs method 'dynamic' or 'fixed-step' (the static solve has no time history)");
    in.relaxation.trajectory_interval_s = o.number("trajectory_interval");
  }
  PostureResult out;
  {
    py::gil_scoped_release release;
    out = run_posture(in);
  }
  // The columns of the CLI's --trajectory CSV: t, then the outputs.
  const py::object trajectory =
      out.trajectory.empty() ? py::object(py::none()) : py::object(table_columns(trajectory_table(out.trajectory)));
  return py::make_tuple(Summary{posture_summary_json(in, out)}, trajectory);
}

/// A coupled model set up once (its beam's sparsity pattern and symbolic factorisation) and
/// solved many times, as CoupledModel is in C++. One solve at a time (a mutex), with the GIL
/// released; every solve is cold, so a result does not depend on the solves before it.
class ModelHandle {
public:
  explicit ModelHandle(const CoupledSettings& settings) : settings_(settings), model_(settings) {}
  py::tuple shape(const std::array<double, 5>& a) {
    const Activations act = activations_of(a);
    act.validate();
    CoupledSolution s;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      s = model_.solve(act);
      model_.estimate_discretisation_error(s);
    }
    py::object fields = succeeded(s.posture.status) ? py::object(nodal_columns(s.shape.nodes)) : py::object(py::none());
    return py::make_tuple(Summary{shape_summary_json(settings_, act, s)}, fields);
  }
private:
  CoupledSettings settings_;
  CoupledModel model_;
  std::mutex mutex_;
};

py::tuple shape_call(const std::array<double, 5>& a, const CoupledSettings& given, double accuracy_m) {
  const Activations act = activations_of(a);
  act.validate();
  CoupledSolution s;
  CoupledSettings settings = given;  // elements: the mesh solved
  {
    py::gil_scoped_release release;
    s = solve_with_accuracy(settings, act, accuracy_m, settings.elements);
  }
  py::object fields = succeeded(s.posture.status) ? py::object(nodal_columns(s.shape.nodes)) : py::object(py::none());
  return py::make_tuple(Summary{shape_summary_json(settings, act, s)}, fields);
}

/// The beam summary of a branch point (its shape; the solver keys are the sweep's).
json branch_point_json(const CoupledSettings& settings, const BranchPoint& p) {
  const BeamOptions in = beam_options(settings, beam_load_from_posture(p.posture, p.activations.ta));
  BeamResult out;
  out.section = p.section;
  out.solution = p.shape;
  out.result.status = SolverStatus::converged;
  out.result.message = "a point of the traced branch";
  json j = beam_summary_json(in, out);
  j["lambda"] = p.lambda;
  j["activations"] = p.activations;
  for (const char* k : {"newton_iterations", "residual_norm", "residual_reference", "last_correction", "accuracy_bound"})
    j.erase(k);
  return j;
}

py::dict boundaries_call(const std::vector<int>& x_muscles, const std::vector<int>& y_muscles,
                         const std::array<double, 2>& x_range, const std::array<double, 2>& y_range,
                         const std::array<double, 5>& fixed, double resolution, int coarse, const CoupledSettings& settings) {
  BoundaryOptions o;
  // The package passes each muscle's place in model order (index_of).
  o.x_muscles = muscles_at(x_muscles);
  o.y_muscles = muscles_at(y_muscles);
  o.x_min = x_range[0];
  o.x_max = x_range[1];
  o.y_min = y_range[0];
  o.y_max = y_range[1];
  o.fixed = activations_of(fixed);
  o.resolution = resolution;
  o.coarse = coarse;
  o.validate();
  const BoundaryResult r = run_interruptible<BoundaryResult>([&](const std::atomic<bool>& stop) {
    return run_boundaries(settings, o, [&](const Progress&) { return !stop.load(); });
  });
  py::dict out;
  out["status"] = to_string(r.status);
  out["message"] = r.message;
  py::list curves;
  for (const BoundaryCurve& c : r.curves) {
    Eigen::VectorXd ax(static_cast<Eigen::Index>(c.points.size())), ay(ax.size()), g(ax.size());
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      ax[static_cast<Eigen::Index>(k)] = c.points[k].a_x;
      ay[static_cast<Eigen::Index>(k)] = c.points[k].a_y;
      g[static_cast<Eigen::Index>(k)] = c.points[k].indicator_m;
    }
    py::dict d;
    d["indicator"] = to_string(c.indicator);
    d["from"] = to_string(c.from);
    d["to"] = to_string(c.to);
    d["closed"] = c.closed;
    d["ends"] = ends_text(c);
    d["a_x"] = ax;
    d["a_y"] = ay;
    d["indicator_value"] = g;
    curves.append(d);
  }
  out["curves"] = curves;
  out["grid_x"] = r.grid_x;
  out["grid_y"] = r.grid_y;
  std::vector<std::string> patterns;
  for (int p : r.grid_pattern) patterns.push_back(p < 0 ? "not converged" : to_string(static_cast<Pattern>(p)));
  out["grid_pattern"] = patterns;
  out["point_solves"] = r.point_solves;
  out["linearizations"] = r.linearizations;
  out["residual_evaluations"] = r.residual_evaluations;
  out["seconds"] = r.seconds;
  return out;
}

using Column = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> column_values(const Column& c, const char* field) {
  if (c.ndim() != 1) throw InvalidInput(field, "must be a one-dimensional array of positions or half-gaps [m]");
  return std::vector<double>(c.data(), c.data() + c.size());
}

/// One prior given to fit: the muscle (0-4), its mean and sigma.
using PriorItem = std::tuple<int, double, double>;

/// The fit as `vfbeam fit` runs it: the observation (points and the features' JSON text, parsed
/// by the command line's own reader, with the pattern's sigma defaulting to the noise), the
/// fit options, validation, the fit and its JSON summary. The Python layer has turned the
/// keyword arguments into muscle indices and numbers and refused a muscle both free and fixed.
py::tuple fit_call(const Column& x1, const Column& x2, double noise, const std::optional<std::string>& features_json,
                 const std::vector<int>& free, const std::array<double, 5>& fixed, const std::array<double, 5>& lower,
                 const std::array<double, 5>& upper, const std::vector<PriorItem>& priors, int starts, int threads,
                 int max_iterations, const std::string& extent, const std::string& search,
                 const CoupledSettings& settings, double accuracy_m) {
  GlottisObservation obs;
  obs.noise_m = noise;
  if (extent == "whole") obs.extent = ObservationExtent::whole;
  else if (extent != "partial") throw InvalidInput("extent", "'" + extent + "'", "{partial, whole}");
  if (!(obs.noise_m > 0.0))
    throw InvalidInput("noise_m", format_value(noise), "(0, 0.015] m (the standard deviation of each observed x2)");
  obs.x1_m = column_values(x1, "x1_m");
  obs.x2_m = column_values(x2, "x2_m");
  if (features_json) read_features_json("features", *features_json, obs);
  FitOptions o;
  o.parameters.free = {false, false, false, false, false};
  for (int k : free) o.parameters.free[static_cast<std::size_t>(k)] = true;
  o.parameters.fixed = activations_of(fixed);
  o.lower = lower;
  o.upper = upper;
  for (const auto& [k, mean, sigma] : priors) o.parameters.priors[static_cast<std::size_t>(k)] = ActivationPrior{mean, sigma};
  o.starts = starts;
  o.threads = threads;
  o.max_iterations = max_iterations;
  o.accuracy_m = accuracy_m;
  if (search == "reduced") o.reduced_search = true;
  else if (search == "activations") o.reduced_search = false;
  else throw InvalidInput("search", "'" + search + "'", "{reduced, activations}");
  obs.validate(settings.beam.L0_m);
  o.validate();
  bool interrupted = false;
  const FitResult r = run_keeping_on_interrupt<FitResult>(
      [&](const std::atomic<bool>& stop) {
        o.should_stop = [&stop] { return stop.load(); };  // at the next point solve
        return run_fit(settings, obs, o, [&](const Progress&) { return !stop.load(); });
      },
      interrupted);
  json j = fit_summary_json(settings, obs, o, r);
  j["warnings"] = json::array();  // the CLI's notes on ineffective options (the Python options have none)
  return py::make_tuple(Summary{std::move(j)}, interrupted);
}

py::dict sweep_call(const std::array<double, 5>& start, const std::array<double, 5>& end, const std::vector<double>& at,
                    double max_step, const CoupledSettings& given, double accuracy_m) {
  SweepOptions o;
  o.path = {activations_of(start), activations_of(end)};
  o.at = at;
  o.engine.max_step = max_step;
  o.accuracy_m = accuracy_m;
  o.validate();
  const SweepResult r = run_interruptible<SweepResult>([&](const std::atomic<bool>& stop) {
    return run_sweep(given, o, [&](const Progress&) { return !stop.load(); });
  });
  py::dict out;
  out["status"] = continuation::to_string(r.status);
  out["message"] = r.message;
  out["points"] = table_columns(branch_table(r));
  out["events"] = table_columns(events_table(r));
  out["warnings"] = r.warnings;
  out["seconds"] = r.seconds;
  out["corrector_failures"] = r.corrector_failures;
  out["elements"] = r.elements;
  out["traces"] = r.traces;
  out["discretisation_error_m"] = r.discretisation_error_m;
  CoupledSettings settings = given;
  settings.elements = r.elements;  // the profiles' mesh
  py::list profiles;
  for (const BranchPoint& p : r.points)
    if (p.requested) profiles.append(py::make_tuple(p.lambda, Summary{branch_point_json(settings, p)}, nodal_columns(p.shape.nodes)));
  out["profiles"] = profiles;
  py::dict work;
  work["residual_evaluations"] = r.work.residual_evaluations;
  work["linearizations"] = r.work.linearizations;
  work["linear_solves"] = r.work.linear_solves;
  work["fallback_solves"] = r.work.fallback_solves;
  work["tangents"] = r.work.tangents;
  work["event_corrections"] = r.work.event_corrections;
  out["work"] = work;
  return out;
}

py::dict batch_call(const Rows& rows, int threads, const CoupledSettings& settings, double accuracy_m) {
  const std::vector<Activations> acts = activation_rows(rows);
  BatchOptions o;
  o.threads = threads;
  o.accuracy_m = accuracy_m;
  o.validate();
  const BatchResult res = run_interruptible<BatchResult>([&](const std::atomic<bool>& stop) {
    BatchOptions oo = o;
    oo.progress = [&](const Progress&) { return !stop.load(); };
    return run_batch(settings, acts, oo);
  });
  py::dict out;
  out["columns"] = table_columns(batch_table(res));
  out["succeeded"] = res.succeeded;
  out["threads"] = res.threads;
  out["seconds"] = res.seconds;
  return out;
}

// ---- phonation ---------------------------------------------------------------------------

/// The phonation options of a call (keys: the Python keyword arguments, checked for type by
/// the package); validated by the library, which names the field.
phonation::PhonationOptions phonation_options(const std::array<double, 5>& a, const py::dict& d,
                                              const CoupledSettings& coupled) {
  using namespace vfbeam::phonation;
  const CallOptions o{d};
  PhonationOptions p;
  p.coupled = coupled;
  p.activations = activations_of(a);
  if (o.has("lung_pressure")) p.lung_pressure_Pa = o.number("lung_pressure");
  if (o.has("glottis"))
    p.glottis = choice<GlottisModel>("glottis", o.text("glottis"), {{"beam", GlottisModel::beam}, {"triangular", GlottisModel::triangular}});
  if (o.has("posture"))
    p.posture = choice<PostureMode>("posture", o.text("posture"),
                                    {{"static", PostureMode::static_equilibrium}, {"transient", PostureMode::transient}});
  if (o.has("duration")) p.duration_s = o.number("duration");
  if (o.has("analysis")) p.analysis_s = o.number("analysis");
  if (o.has("vowel") && o.has("tract")) throw InvalidInput("tract", "give vowel or tract, not both");
  if (o.has("vowel")) p.vocal_tract = vowel_tract(o.text("vowel"));
  if (o.has("tract")) p.vocal_tract = read_tract_csv(o.text("tract"), "tract");
  if (o.has("noise")) p.noise = choice<bool>("noise", o.text("noise"), {{"on", true}, {"off", false}});
  if (o.has("seed")) p.seed = d["seed"].cast<std::uint64_t>();
  if (o.has("distance")) p.distance_m = o.number("distance");
  if (o.has("reference_compatible")) p.reference_compatible = d["reference_compatible"].cast<bool>();
  p.validate();
  return p;
}

/// The signals of a run as one (14, n) float64 array in the order of phonation_signal_names.
py::array_t<double> signal_rows(const phonation::PhonationSignals& s) {
  const auto n = static_cast<py::ssize_t>(s.samples.size());
  py::array_t<double> a({py::ssize_t{14}, n});
  double* out = a.mutable_data();
  for (py::ssize_t k = 0; k < n; ++k) {
    const phonation::PhonationSample& x = s.samples[static_cast<std::size_t>(k)];
    const double v[14] = {static_cast<double>(k + 1) / s.fs_hz, x.a_g_m2, x.a_m_m2, x.a_pgo_m2, x.U_g_m3s, x.U_t_m3s,
                          x.P_sub_Pa, x.P_sup_Pa, x.P_out_Pa, x.state.x_u_m, x.state.x_l_m, x.state.x_b_m,
                          x.alpha_u, x.alpha_l};
    for (int r = 0; r < 14; ++r) out[r * n + k] = v[r];
  }
  return a;
}

py::tuple phonate_call(const std::array<double, 5>& a, const py::dict& d, bool signals, const CoupledSettings& coupled) {
  using namespace vfbeam::phonation;
  PhonationOptions p = phonation_options(a, d, coupled);
  p.record_signals = signals;
  const PhonationResult r = run_interruptible<PhonationResult>([&](const std::atomic<bool>&) { return run_phonation(p); });
  return py::make_tuple(py::cast(Summary{json(r)}), signal_rows(r.signals));
}

py::dict phonate_batch_call(const Rows& rows, const py::array_t<double, py::array::c_style | py::array::forcecast>& pressures,
                            int threads, const py::dict& d, const CoupledSettings& coupled) {
  using namespace vfbeam::phonation;
  const std::vector<Activations> acts = activation_rows(rows);
  if (pressures.ndim() != 1 || static_cast<std::size_t>(pressures.shape(0)) != acts.size())
    throw InvalidInput("lung_pressure", "must be a number or one value per row");
  PhonationBatchOptions bo;
  bo.threads = threads;
  bo.validate();
  std::vector<PhonationOptions> opts;
  const PhonationOptions base = phonation_options({0, 0, 0, 0, 0}, d, coupled);
  const auto P = pressures.unchecked<1>();
  for (std::size_t k = 0; k < acts.size(); ++k) {
    PhonationOptions o = base;
    o.activations = acts[k];
    o.lung_pressure_Pa = P(static_cast<py::ssize_t>(k));
    opts.push_back(o);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<PhonationResult> res =
      run_interruptible<std::vector<PhonationResult>>([&](const std::atomic<bool>&) { return phonate_batch(opts, bo); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto n = static_cast<py::ssize_t>(res.size());
  py::dict out;
  const char* muscles[] = {"a_lca", "a_ia", "a_pca", "a_ct", "a_ta"};
  for (int m = 0; m < 5; ++m) {
    py::array_t<double> c(n);
    for (py::ssize_t k = 0; k < n; ++k) c.mutable_at(k) = acts[static_cast<std::size_t>(k)].muscle(m);
    out[muscles[m]] = c;
  }
  out["lung_pressure_pa"] = py::array_t<double>(n, pressures.data());
  py::list status;
  py::array_t<bool> osc(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    status.append(py::str(to_string(res[static_cast<std::size_t>(k)].status)));
    osc.mutable_at(k) = res[static_cast<std::size_t>(k)].measures.oscillates;
  }
  out["status"] = py::module_::import("numpy").attr("array")(status, py::arg("dtype") = "O");
  out["oscillates"] = osc;
  // One float column per measure, NaN where a row's measure does not exist.
  const json keys = phonation_measures_json(PhonationMeasures{});
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    py::array_t<double> c(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      const json v = phonation_measures_json(res[static_cast<std::size_t>(k)].measures)[it.key()];
      c.mutable_at(k) = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
    }
    out[py::str(it.key())] = c;
  }
  py::dict result;
  result["columns"] = out;
  result["seconds"] = seconds;
  return result;
}

/// Seconds of `repeat` C++ point solves, as a C++ program calls them (a model, a solve, the
/// summary): the baseline of the Python overhead benchmark.
double time_shape(const std::array<double, 5>& a, int repeat) {
  py::gil_scoped_release release;
  const CoupledSettings settings;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t sink = 0;
  for (int k = 0; k < repeat; ++k) {
    CoupledModel model(settings);
    const CoupledSolution s = model.solve(activations_of(a));
    sink += shape_summary_json(settings, activations_of(a), s).size();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sink > 0 ? seconds : -1.0;
}

/// Seconds of the C++ batch of `rows` with its result table (the Python batch's baseline).
double time_batch(const Rows& rows, int threads) {
  const std::vector<Activations> acts = activation_rows(rows);
  py::gil_scoped_release release;
  const auto t0 = std::chrono::steady_clock::now();
  BatchOptions o;
  o.threads = threads;
  const BatchResult res = run_batch(CoupledSettings{}, acts, o);
  const std::size_t n = batch_table(res).rows();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return n == acts.size() ? seconds : -1.0;
}

}  // namespace

PYBIND11_MODULE(_vfbeam, m) {
  m.doc() = "vfbeam's C++ library (use the package vfbeam, not this module)";
  m.attr("__version__") = version_string;
  m.attr("max_elements") = kMaxBeamElements;

  static py::exception<InvalidInput> invalid_input(m, "InvalidInput", PyExc_ValueError);
  static py::exception<SolverFailure> solver_failure(m, "SolverFailure", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      // The field's name goes with the message, so the package can name the argument.
      py::object exc = py::reinterpret_borrow<py::object>(invalid_input)(py::str(e.what()));
      exc.attr("field") = e.parameter();
      PyErr_SetObject(invalid_input.ptr(), exc.ptr());
    } catch (const SolverFailure& e) {
      solver_failure(e.what());
    } catch (const OutputFailure& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<Summary>(m, "Summary")
      .def("__getitem__", &Summary::get)
      .def("__contains__", &Summary::contains)
      .def("keys", &Summary::keys)
      .def("to_python", [](const Summary& s) { return to_python(s.value); });

  // The settings of the coupled calls, built (and validated) once per set of options.
  py::class_<CoupledSettings>(m, "CoupledSettings")
      .def_property_readonly("set", [](const CoupledSettings& c) { return c.set; })
      .def_property_readonly("elements", [](const CoupledSettings& c) { return c.elements; });
  m.def("coupled_settings", &coupled_settings, py::arg("options"));
  py::class_<ModelHandle>(m, "Model")
      .def(py::init<const CoupledSettings&>(), py::arg("settings"))
      .def("shape", &ModelHandle::shape, py::arg("activations"));
  m.def("beam", &beam_call, py::arg("strain"), py::arg("theta_g"), py::arg("a_ta"), py::arg("options"));
  m.def("posture", &posture_call, py::arg("activations"), py::arg("options"));
  m.def("shape", &shape_call, py::arg("activations"), py::arg("settings"), py::arg("accuracy_m") = 0.0);
  m.def("sweep", &sweep_call, py::arg("start"), py::arg("end"), py::arg("at"), py::arg("max_step"), py::arg("settings"),
        py::arg("accuracy_m") = 0.0);
  m.def("boundaries", &boundaries_call, py::arg("x_muscles"), py::arg("y_muscles"), py::arg("x_range"),
        py::arg("y_range"), py::arg("fixed"), py::arg("resolution"), py::arg("coarse"), py::arg("settings"));
  m.def("fit", &fit_call, py::arg("x1"), py::arg("x2"), py::arg("noise"), py::arg("features_json"), py::arg("free"),
        py::arg("fixed"), py::arg("lower"), py::arg("upper"), py::arg("priors"), py::arg("starts"), py::arg("threads"),
        py::arg("max_iterations"), py::arg("extent"), py::arg("search"), py::arg("settings"),
        py::arg("accuracy_m") = 0.0);
  m.def("batch", &batch_call, py::arg("activations"), py::arg("threads"), py::arg("settings"),
        py::arg("accuracy_m") = 0.0);
  m.def("phonate", &phonate_call, py::arg("activations"), py::arg("options"), py::arg("signals"), py::arg("settings"));
  m.def("phonate_batch", &phonate_batch_call, py::arg("activations"), py::arg("lung_pressure"), py::arg("threads"),
        py::arg("options"), py::arg("settings"));
  m.def("option_of_field", &option_of_field, py::arg("field"));
  m.def("params", [](const std::string& set) { return to_python(to_json(BeamParameters{}, set)); }, py::arg("set"));
  m.def("time_shape", &time_shape, py::arg("activations"), py::arg("repeat"));
  m.def("time_batch", &time_batch, py::arg("activations"), py::arg("threads"));
}
