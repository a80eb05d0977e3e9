// libFuzzer target: the activation-input parsers — the --start/--end activation lists, the --at
// λ lists, the batch's --grid specification and its CSV activation tables.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace {

void require_in_range(const vfbeam::Activations& a) {
  for (double v : {a.lca, a.ia, a.pca, a.ct, a.ta})
    if (!(v >= 0.0 && v <= 1.0)) std::abort();  // accepted values are in range
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    require_in_range(vfbeam::cli::parse_activation_list("--start", text));
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    for (double l : vfbeam::cli::parse_lambda_list("--at", text))
      if (!(l >= 0.0 && l <= 1.0)) std::abort();
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    const auto rows = vfbeam::cli::parse_activation_grid("--grid", text, 1000);
    if (rows.empty() || rows.size() > 1000) std::abort();  // a grid has 1 … max_rows rows
    for (const auto& a : rows) require_in_range(a);
  } catch (const vfbeam::InvalidInput&) {
  }
  try {
    const auto rows = vfbeam::cli::parse_activation_table("input.csv", text);
    if (rows.empty()) std::abort();  // no data rows is an error, not an empty table
    for (const auto& a : rows) require_in_range(a);
  } catch (const vfbeam::InvalidInput&) {
  }
  return 0;
}
