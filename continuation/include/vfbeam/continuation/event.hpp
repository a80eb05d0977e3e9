#pragma once
/// \file event.hpp
/// The typed record of a special point found by the continuation engine: a sign change of a
/// continuous event function, a change of a label, a fold, or a jump over a discontinuity.
#include <cmath>
#include <cstddef>

namespace vfbeam::continuation {

enum class EventKind {
  sign_change,   ///< a continuous event's function g changed sign
  label_change,  ///< a label event's label changed
  fold,          ///< the λ component of the tangent changed sign
  jump,          ///< the branch jumped over a discontinuity of F (corrections at fixed λ)
};
const char* to_string(EventKind k);

struct Event {
  EventKind kind = EventKind::sign_change;
  /// sign_change: index of the continuous event, label_change: index of the label event,
  /// each counted in the order the engine's add_event received them; 0 otherwise.
  std::size_t detector = 0;
  /// The λ of the event's point: the first point found with the new label or sign (for a
  /// jump, the far end of the jump).
  double lambda = 0.0;
  /// The λ of the nearest point known with the old label or sign: |lambda − lambda_before|
  /// bounds the location error (event_tol, or the width of a gap without solutions inside a
  /// jump). For a jump: the λ where the jump starts.
  double lambda_before = 0.0;
  /// label_change: the labels before and after; sign_change: the signs of g before and
  /// after (−1 for g < 0, +1 for g ≥ 0); 0 otherwise.
  int from = 0, to = 0;
  /// Located by corrections at fixed λ between the two ends of a jump.
  bool in_jump = false;
  /// For a jump and for every event located inside one: the λ where the jump starts.
  double jump_from_lambda = NAN;
};

}  // namespace vfbeam::continuation
