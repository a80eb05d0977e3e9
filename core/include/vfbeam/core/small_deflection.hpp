#pragma once
/// \file small_deflection.hpp
/// The validity of the model's small-deflection assumption (the paper's assumption 6): the
/// beam theory is linear in the slope w' of the fold.

namespace vfbeam {

/// The largest |w'| the small-deflection assumption is trusted to [–]: at |w'| = 0.3 the
/// linearised curvature w'' differs from the exact w''/(1+w'²)^{3/2} by 12 % and the fold is
/// 4 % longer than its projection on the chord; beyond it a solution carries a warning.
inline constexpr double kSmallDeflectionSlopeBound = 0.3;

}  // namespace vfbeam
