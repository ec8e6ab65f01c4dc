#pragma once
/// \file SIGINT/SIGTERM during a run. While the time loop runs, the handler only raises a flag;
/// the loop polls it after each step, acknowledges it on stderr, finishes that step, writes a
/// checkpoint and the outputs, prints how to resume and returns (the app exits with 128 +
/// signal). During set-up (reading meshes, allocating, before the first step) there is nothing
/// to save: the process ends at once with the signal's default action, after one line on
/// stderr.
///
/// One request is one request however it is delivered: GNU `timeout` sends SIGTERM to the child
/// and again to its process group, a terminal's Ctrl-C reaches every process of the group. A
/// repeated signal ends the process at once only when it arrives after the run acknowledged the
/// first (the "stopping after this step" line) and at least kRepeatSeconds after the first;
/// earlier repeats are the same request and are ignored.
///
/// install_interrupt_handlers() also ignores SIGXFSZ, so a write beyond the file-size limit
/// (`ulimit -f`) fails with EFBIG and is reported like a full disk instead of killing the
/// process.
namespace velum::sim {

/// A repeat signal this soon after the first is the same request (seconds).
inline constexpr double kRepeatSeconds = 1.0;

/// What a signal does: stop after the current step (the time loop), or end the process at once
/// (set-up).
enum class InterruptMode { stop_after_step, exit_now };

/// Installs the handlers for SIGINT and SIGTERM in mode stop_after_step and ignores SIGXFSZ
/// (idempotent).
void install_interrupt_handlers();
/// Restores the actions that were in place before install_interrupt_handlers().
void remove_interrupt_handlers();
/// Sets what the next signal does.
void set_interrupt_mode(InterruptMode mode);
/// The signal received since the last clear (SIGINT, SIGTERM), or 0.
int interrupt_signal();
inline bool interrupt_requested() {
  return interrupt_signal() != 0;
}
/// The time loop saw the request and says so (prints one line on stderr the first time): from
/// now on a repeat at least kRepeatSeconds after the first signal ends the process at once.
void acknowledge_interrupt();
/// Raises the flag as a signal would (tests, or a driver that wants to stop a run).
void request_interrupt(int signal);
/// Clears the flag and the acknowledgement.
void clear_interrupt();
/// "SIGINT", "SIGTERM", else "signal N".
const char* signal_name(int signal);

} // namespace velum::sim
