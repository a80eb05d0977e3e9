// The names from before the entry points' one convention (docs/layout.md, "Entry points"):
// they still compile, as deprecated aliases, and give what the new names give. Their
// deprecation warning is what they are for; it is silenced here, in this file only.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "vfbeam/io/shape_summary.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

using namespace vfbeam;

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

TEST_CASE("the deprecated names still compile and give what run_<command> gives", "[solvers][coupled][deprecated]") {
  static_assert(std::is_same_v<BeamRunInput, BeamOptions>);
  static_assert(std::is_same_v<BeamRunOutput, BeamResult>);
  static_assert(std::is_same_v<PostureRunInput, PostureOptions>);
  static_assert(std::is_same_v<PostureRunOutput, PostureResult>);
  // The boundaries and the fit take seconds: their old names (and the old callbacks of the
  // line alone) are checked to resolve, not run; each is one line that calls the new name.
  using Line = std::function<bool(const std::string&)>;
  const CoupledSettings* none = nullptr;  // unevaluated: only the overloads are resolved
  static_assert(std::is_same_v<decltype(trace_boundaries(*none, BoundaryOptions{})), BoundaryResult>);
  static_assert(std::is_same_v<decltype(trace_boundaries(*none, BoundaryOptions{}, Line{})), BoundaryResult>);
  static_assert(std::is_same_v<decltype(fit_activations(*none, GlottisObservation{}, FitOptions{})), FitResult>);
  static_assert(std::is_same_v<decltype(fit_activations(*none, GlottisObservation{}, FitOptions{}, Line{})), FitResult>);

  const CoupledSettings settings;
  const Activations a{0.6, 0.6, 0, 0, 0.1};
  const CoupledSolution old_shape = solve_shape(settings, a);
  const CoupledSolution shape = run_shape(settings, a);
  REQUIRE(shape.status == SolverStatus::converged);
  CHECK(old_shape.status == shape.status);
  CHECK(old_shape.shape.pattern == shape.shape.pattern);
  CHECK(old_shape.shape.nodes.x2_m == shape.shape.nodes.x2_m);  // bit for bit: the same solve

  const BatchResult old_batch = solve_batch(settings, {a});
  const BatchResult batch = run_batch(settings, {a});
  REQUIRE(old_batch.rows.size() == 1);
  REQUIRE(batch.rows.size() == 1);
  CHECK(old_batch.rows[0].status == batch.rows[0].status);
  CHECK(old_batch.rows[0].shape.gap_area_m2 == batch.rows[0].shape.gap_area_m2);
  CHECK(batch.rows[0].shape.gap_area_m2 == shape.shape.gap_area_m2);

  const PostureRunOutput old_posture = posture_run_output(shape.posture);
  CHECK(old_posture.outputs.theta_g == posture_result(shape.posture).outputs.theta_g);
  const PostureRunInput old_posture_in = posture_run_input(settings, a);
  CHECK(old_posture_in.activations.ta == posture_options(settings, a).activations.ta);

  const BeamRunInput old_beam_in = beam_run_input(settings, shape.load);
  const BeamRunOutput old_beam = run_beam(old_beam_in);
  const BeamResult beam = run_beam(beam_options(settings, shape.load));
  CHECK(old_beam.solution.nodes.x2_m == beam.solution.nodes.x2_m);
}

#pragma GCC diagnostic pop
