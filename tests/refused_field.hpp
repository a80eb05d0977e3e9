#pragma once
// The field an options struct's validate() names when it refuses a value: the tests of every
// options struct check their errors through this one helper.
#include <string>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::test {

/// `options` after `edit`, validated: the parameter() of the InvalidInput it throws, or
/// "(accepted)" when it throws none.
template <class Options, class Edit>
std::string refused_field(Options options, const Edit& edit) {
  edit(options);
  try {
    options.validate();
  } catch (const InvalidInput& e) {
    return e.parameter();
  }
  return "(accepted)";
}

}  // namespace vfbeam::test
