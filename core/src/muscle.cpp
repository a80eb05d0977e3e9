#include "vfbeam/core/muscle.hpp"

#include <string>

namespace vfbeam {

std::optional<Muscle> muscle_named(std::string_view name) {
  std::string key(name);
  for (char& c : key)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  if (key.rfind("a_", 0) == 0) key.erase(0, 2);
  for (Muscle m : kMuscles)
    if (key == to_string(m)) return m;
  return std::nullopt;
}

}  // namespace vfbeam
