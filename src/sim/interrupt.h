// Stopping a run or a sweep cleanly on SIGINT or SIGTERM.
//
// The handlers only record the signal in an atomic flag; the closed loop
// polls it once per control period and stops with status "interrupted"
// (its rows so far are kept and written like those of any stopped run),
// and a sweep starts no new run and abandons the running ones without
// recording them. A second signal of the same kind ends the process at
// once (the default action), for a run that does not reach its next poll.
#pragma once

namespace auvdive {

// The status of a run stopped by a signal.
inline constexpr const char* kInterruptedStatus = "interrupted";

// Installs the handlers of SIGINT and SIGTERM (idempotent). Commands that
// poll interrupt_requested() call it; the others keep the default action.
void install_interrupt_handlers();

// True once SIGINT or SIGTERM arrived after install_interrupt_handlers().
bool interrupt_requested();

// The signal that arrived (SIGINT or SIGTERM), 0 if none.
int interrupt_signal();

// The exit status of a process stopped by the signal: 128 + its number
// (130 for SIGINT, 143 for SIGTERM), as a shell reports it; 1 if none.
int interrupt_exit_status();

}  // namespace auvdive
