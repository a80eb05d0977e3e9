// Uses the installed vfbeam through its one-call entry points: a coupled point solve of the
// paper's complete-closure case (a_lca = a_ia = 0.45, a_ta = 0.7) must converge with the
// pattern `complete`; its JSON summary, a beam run from the same load, and a parameter file
// read back must agree with it; bad input must throw the library's InvalidInput naming the
// field.
#include <cstdio>
#include <cstring>

#include "vfbeam/vfbeam.hpp"

int main() {
  using namespace vfbeam;
  const CoupledSettings settings;
  const CoupledSolution s = run_shape(settings, Activations{0.45, 0.45, 0.0, 0.0, 0.7});
  std::printf("vfbeam %s: %s, %s, strain %.5f\n", version_string, to_string(s.status), to_string(s.shape.pattern),
              s.load.strain);
  bool ok = succeeded(s.status) && s.shape.pattern == Pattern::complete &&
            std::strcmp(version_string, VFBEAM_VERSION_STRING) == 0;

  const nlohmann::json summary = shape_summary_json(settings, Activations{0.45, 0.45, 0.0, 0.0, 0.7}, s);
  ok = ok && summary["beam"]["pattern"] == "complete" && s.shape.nodes.size() == settings.elements + 1;

  BeamOptions beam;
  beam.load = s.load;
  const BeamResult b = run_beam(beam);
  ok = ok && b.solution.nodes.x2_m.isApprox(s.shape.nodes.x2_m, 1e-9);

  const ParameterFile file = parse_parameter_file(to_json(BeamParameters{}, "Titze2006").dump());
  ok = ok && file.posture_set == "Titze2006";
  try {
    run_shape(settings, Activations{2.0, 0, 0, 0, 0});
    ok = false;
  } catch (const Error& e) {
    const auto* bad = dynamic_cast<const InvalidInput*>(&e);
    ok = ok && bad && bad->parameter() == "a_lca";
  }
  std::printf("%s\n", ok ? "consumer: ok" : "consumer: FAILED");
  return ok ? 0 : 1;
}
