#include "vfbeam/core/vocal_process_load.hpp"

#include <cmath>
#include <utility>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

void VocalProcessLoad::validate() const {
  const std::pair<const char*, double> fields[] = {
      {"vocal_process_load.fx_N", fx_N}, {"vocal_process_load.fy_N", fy_N}, {"vocal_process_load.moment_N_m", moment_N_m}};
  for (const auto& [name, v] : fields)
    if (!std::isfinite(v)) throw InvalidInput(name, format_value(v), "(-inf, inf)");
}

}  // namespace vfbeam
