#pragma once
/// \file interrupt.hpp
/// Ctrl-C (SIGINT) as a request to stop a long command: the first one sets a flag that the
/// command's progress callbacks read, so the library stops at its next checkpoint and the
/// command writes what is complete; a second one ends the process at once (the default action).

namespace vfbeam::cli {

/// The exit status of a command stopped by Ctrl-C: 128 + SIGINT, as a shell reports it.
inline constexpr int kExitInterrupted = 130;

/// Install the handler (once per process; a later call does nothing).
void catch_interrupts();

/// True once SIGINT has arrived after catch_interrupts().
bool interrupt_requested();

}  // namespace vfbeam::cli
