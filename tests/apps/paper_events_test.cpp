#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>

#include "vfbeam/cli/paper.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

using namespace vfbeam;

namespace {

bool in_contact(const BeamSolution& s) { return s.contact.contact_length_m > 0.0; }

/// An event of `kind` with λ in [lo, hi] (and detail `detail` when given).
bool has_event(const SweepResult& r, const std::string& kind, double lo, double hi, const std::string& detail = {}) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const BranchEvent& e) {
    return to_string(e.kind) == kind && e.lambda >= lo && e.lambda <= hi && (detail.empty() || e.detail == detail);
  });
}

}  // namespace

TEST_CASE("paper maneuvers: every change of pattern, contact and xi02 sign between branch points has its event",
          "[apps][paper][events]") {
  const CoupledSettings settings;
  CoupledModel model(settings);
  int in_jump = 0;
  for (const cli::Maneuver& m : cli::paper_maneuvers()) {
    const SweepResult r = run_sweep(settings, cli::paper_sweep_options(m));
    REQUIRE(r.status == continuation::Status::finished);
    for (std::size_t i = 1; i < r.points.size(); ++i) {
      const BranchPoint& p = r.points[i - 1];
      const BranchPoint& q = r.points[i];
      if (!p.note.empty() || !q.note.empty()) continue;  // a point solve inside a jump, not on the branch
      INFO(m.id << ": points at lambda = " << p.lambda << " and " << q.lambda);
      if (p.shape.pattern != q.shape.pattern)
        CHECK(has_event(r, "pattern_change", p.lambda, q.lambda,
                        std::string(to_string(p.shape.pattern)) + "->" + to_string(q.shape.pattern)));
      if (in_contact(p.shape) != in_contact(q.shape))
        CHECK(has_event(r, in_contact(q.shape) ? "contact_onset" : "contact_loss", p.lambda, q.lambda));
      if ((p.posture.xi02 < 0) != (q.posture.xi02 < 0))
        CHECK(has_event(r, q.posture.xi02 < 0 ? "vocal_process_closure" : "vocal_process_opening", p.lambda, q.lambda));
    }
    // Independent point solves either side of the events located inside a jump: the old state
    // just before the last λ known with it, the new one just beyond the event. (Between the
    // two the balance may have no root; the point solve then falls back to the steady state of
    // the dynamics on the collision switch, which is neither side.)
    for (const BranchEvent& e : r.events) {
      if (!e.in_jump) continue;
      ++in_jump;
      const double h = 1e-5;
      const CoupledSolution before = model.solve(m.path.at(e.lambda_before - h));
      const CoupledSolution after = model.solve(m.path.at(e.lambda + h));
      REQUIRE(succeeded(before.status));
      REQUIRE(succeeded(after.status));
      INFO(m.id << ": " << to_string(e.kind) << " at lambda = " << e.lambda << ", last old state at " << e.lambda_before
                << "; statuses " << to_string(before.posture.status) << ", " << to_string(after.posture.status));
      CHECK(e.lambda_before < e.lambda);
      const auto jump = std::find_if(r.events.begin(), r.events.end(),
                                     [&](const BranchEvent& d) { return d.kind == BranchEventKind::discontinuity && d.lambda >= e.lambda; });
      REQUIRE(jump != r.events.end());
      CHECK(e.lambda_before >= jump->lambda_before);  // between the jump's ends
      if (e.kind == BranchEventKind::contact_onset || e.kind == BranchEventKind::contact_loss) {
        CHECK(in_contact(before.shape) == (e.kind == BranchEventKind::contact_loss));
        CHECK(in_contact(after.shape) == (e.kind == BranchEventKind::contact_onset));
      } else if (e.kind == BranchEventKind::vocal_process_closure || e.kind == BranchEventKind::vocal_process_opening) {
        CHECK((before.posture.outputs.xi02 < 0) == (e.kind == BranchEventKind::vocal_process_opening));
        CHECK((after.posture.outputs.xi02 < 0) == (e.kind == BranchEventKind::vocal_process_closure));
      } else if (e.kind == BranchEventKind::pattern_change) {
        CHECK(std::string(to_string(before.shape.pattern)) + "->" + to_string(after.shape.pattern) == e.detail);
      }
    }
    if (m.id == "4_adductors") {
      // hourglass at 0.493 and posterior-opening at 0.49343 by point solves.
      CHECK(has_event(r, "pattern_change", 0.493, 0.49343, "hourglass->posterior-opening"));
    }
  }
  CHECK(in_jump >= 3);  // 1_lca_ia: contact onset and closure; 3_ta_hourglass: closure
}
