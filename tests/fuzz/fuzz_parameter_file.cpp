// libFuzzer target: the JSON parameter-file parser. Every input must either parse into a
// validated parameter set or be rejected with vfbeam::InvalidInput; nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/core/invalid_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vfbeam::ParameterFile f = vfbeam::parse_parameter_file(text);
    f.beam.validate();  // an accepted file is valid
    (void)vfbeam::posture_parameters(f.posture_set.empty() ? "Alzamendi2020" : f.posture_set, f.posture);
    (void)vfbeam::to_json(f.beam, f.posture_set.empty() ? "Alzamendi2020" : f.posture_set).dump();
  } catch (const vfbeam::InvalidInput&) {
    // a clean rejection
  }
  return 0;
}
