// libFuzzer target: the inverse problem's input parsers — the observed points (CSV with header
// x1,x2), the features file (JSON), and the --bounds and --prior lists — with the
// observation's validation. What they accept must satisfy their contracts.
#include <cmath>
#include <cstddef>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

#include "vfbeam/cli/fit_input.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/io/observation_json.hpp"
#include "vfbeam/solvers/inverse/glottis_observation.hpp"

namespace {

constexpr double kL0 = 15e-3;  // the paper's rest length [m]

void check_validated(const vfbeam::GlottisObservation& o) {
  try {
    o.validate(kL0);
  } catch (const vfbeam::InvalidInput&) {
    return;
  }
  if (o.x1_m.size() != o.x2_m.size() || o.x1_m.size() == 1) std::abort();
  for (std::size_t i = 0; i < o.x1_m.size(); ++i)
    if (!(o.x1_m[i] >= 0.0 && o.x1_m[i] <= 1.5 * kL0) || !std::isfinite(o.x2_m[i])) std::abort();
  if (!(o.noise_m > 0.0)) std::abort();
  for (const auto* f : {&o.posterior_gap_m, &o.max_gap_m, &o.gap_area_m2, &o.glottic_angle_deg})
    if (*f && (!std::isfinite((*f)->value) || !((*f)->sigma > 0.0))) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    vfbeam::GlottisObservation o;
    vfbeam::cli::parse_observed_csv("obs.csv", text, o);
    if (o.x1_m.empty() || o.x1_m.size() != o.x2_m.size()) std::abort();  // rows, two columns each
    for (std::size_t i = 0; i < o.x1_m.size(); ++i)
      if (!std::isfinite(o.x1_m[i]) || !std::isfinite(o.x2_m[i])) std::abort();
    check_validated(o);
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    vfbeam::GlottisObservation o;
    vfbeam::read_features_json("features.json", text, o);
    if (o.features() == 0) std::abort();  // an empty object is refused
    check_validated(o);
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    std::array<double, 5> lo{0, 0, 0, 0, 0}, hi{1, 1, 1, 1, 1};
    vfbeam::cli::parse_bounds("--bounds", text, lo, hi);
    for (int k = 0; k < 5; ++k)
      if (!(lo[k] >= 0.0 && lo[k] < hi[k] && hi[k] <= 1.0)) std::abort();
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    std::array<std::optional<vfbeam::ActivationPrior>, 5> priors;
    vfbeam::cli::parse_priors("--prior", text, priors);
    for (const auto& p : priors)
      if (p && !(p->mean >= 0.0 && p->mean <= 1.0 && p->sigma > 0.0 && p->sigma <= 100.0)) std::abort();
  } catch (const vfbeam::InvalidInput&) {
  }
  return 0;
}
