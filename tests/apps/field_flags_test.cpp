// The command line names library fields by its flags: checked on the errors the library
// really throws, so a renamed field cannot slip past the mapping.
#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "vfbeam/cli/field_flags.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

using namespace vfbeam;

namespace {

/// The message `call` throws, as command `command` prints it.
std::string printed(const std::string& command, const std::function<void()>& call) {
  try {
    call();
  } catch (const InvalidInput& e) {
    return cli::message_with_flag(command, e);
  }
  FAIL("no InvalidInput thrown");
  return {};
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

TEST_CASE("library errors reach the user with the command's flag", "[apps]") {
  CHECK(starts_with(printed("shape", [] { Activations{1.2, 0, 0, 0, 0}.validate(); }), "--lca: value 1.2"));
  CHECK(starts_with(printed("shape", [] { Activations{0, 0, 0, 0, -1}.validate(); }), "--ta: "));
  // beam takes the TA activation as --a-ta.
  CHECK(starts_with(printed("beam", [] { Activations{0, 0, 0, 0, -1}.validate(); }), "--a-ta: "));
  CHECK(starts_with(printed("posture", [] { posture_parameter_set("Titze2007"); }), "--set: 'Titze2007'"));
  CHECK(starts_with(printed("shape", [] {
                      CoupledSettings c;
                      c.elements = 0;
                      c.validate();
                    }),
                    "--elements: "));
  CHECK(starts_with(printed("shape", [] {
                      PatternOptions p;
                      p.closure_threshold_m = -1;
                      p.validate();
                    }),
                    "--closure-threshold: "));
  CHECK(starts_with(printed("batch", [] {
                      BatchOptions b;
                      b.threads = -1;
                      b.validate();
                    }),
                    "--threads: "));
  for (const auto& [field, flag] : {std::pair<const char*, const char*>{"at", "--at: "}, {"engine.max_step", "--max-step: "},
                                    {"end", "--end: "}}) {
    INFO(field);
    SweepOptions o;
    o.path.end.ta = 1;
    if (std::string(field) == "at") o.at = {2.0};
    if (std::string(field) == "engine.max_step") o.engine.max_step = 0;
    if (std::string(field) == "end") o.path.end.ta = 0;
    CHECK(starts_with(printed("sweep", [&] { o.validate(); }), flag));
  }
  // A field without a flag keeps its own name (a parameter file's key path, a library option).
  CHECK(cli::flag_of_field("shape", "beam.L0_m") == "beam.L0_m");
  CHECK(cli::flag_of_field("sweep", "engine.min_step") == "engine.min_step");
}
