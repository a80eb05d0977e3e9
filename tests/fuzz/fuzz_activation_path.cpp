// libFuzzer target: the --start/--end activation-list parser and the --at λ-list parser.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/core/invalid_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vfbeam::Activations a = vfbeam::cli::parse_activation_list("--start", text);
    for (double v : {a.lca, a.ia, a.pca, a.ct, a.ta})
      if (!(v >= 0.0 && v <= 1.0)) std::abort();  // accepted values are in range
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    for (double l : vfbeam::cli::parse_lambda_list("--at", text))
      if (!(l >= 0.0 && l <= 1.0)) std::abort();
  } catch (const vfbeam::InvalidInput&) {
  }
  return 0;
}
