#include "velum/sim/signal_handler.hpp"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <unistd.h>

namespace velum::sim {

namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_acknowledged = 0;
volatile std::sig_atomic_t g_exit_now = 0;
timespec g_first{}; // when g_signal was set (written by the handler before g_signal)

// Only async-signal-safe calls below (write, clock_gettime, signal, raise).
void write_stderr(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  const ssize_t w = ::write(STDERR_FILENO, s, n);
  (void)w;
}

[[noreturn]] void die(int sig) {
  std::signal(sig, SIG_DFL);
  std::raise(sig);
  ::_exit(128 + sig); // where the default action does not end the process
}

extern "C" void on_interrupt(int sig) {
  if (g_exit_now) {
    write_stderr(sig == SIGINT ? "\nvelum: SIGINT during set-up: stopped (nothing to save)\n"
                               : "\nvelum: SIGTERM during set-up: stopped (nothing to save)\n");
    die(sig);
  }
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  if (g_signal == 0) {
    g_first = now;
    g_signal = sig;
    return;
  }
  // A repeat: the same request unless the run acknowledged the first and time has passed.
  const double since = static_cast<double>(now.tv_sec - g_first.tv_sec) +
                       1e-9 * static_cast<double>(now.tv_nsec - g_first.tv_nsec);
  if (g_acknowledged && since >= kRepeatSeconds) die(sig);
}

// The actions in place before install_interrupt_handlers(), restored by remove_...().
struct sigaction g_previous[3];
bool g_installed = false;

} // namespace

void install_interrupt_handlers() {
  if (g_installed) return;
  g_exit_now = 0;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT); // one handler at a time
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART; // an interrupted write resumes instead of failing with EINTR
  sigaction(SIGINT, &sa, &g_previous[0]);
  sigaction(SIGTERM, &sa, &g_previous[1]);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &g_previous[2]);
  g_installed = true;
}

void remove_interrupt_handlers() {
  if (!g_installed) return;
  sigaction(SIGINT, &g_previous[0], nullptr);
  sigaction(SIGTERM, &g_previous[1], nullptr);
  sigaction(SIGXFSZ, &g_previous[2], nullptr);
  g_exit_now = 0;
  g_installed = false;
}

void set_interrupt_mode(InterruptMode mode) {
  // A request already pending stays pending: the time loop honours it after its first step.
  g_exit_now = mode == InterruptMode::exit_now ? 1 : 0;
}

int interrupt_signal() {
  return static_cast<int>(g_signal);
}

void acknowledge_interrupt() {
  if (g_signal == 0 || g_acknowledged) return;
  std::fprintf(stderr,
               "\nvelum: %s received: finishing this step, then writing a checkpoint and the "
               "outputs (send it again, a second or more from now, to stop at once)\n",
               signal_name(g_signal));
  std::fflush(stderr);
  g_acknowledged = 1;
}

void request_interrupt(int sig) {
  ::clock_gettime(CLOCK_MONOTONIC, &g_first);
  g_signal = sig;
}

void clear_interrupt() {
  g_signal = 0;
  g_acknowledged = 0;
}

const char* signal_name(int sig) {
  switch (sig) {
  case SIGINT:
    return "SIGINT";
  case SIGTERM:
    return "SIGTERM";
  default:
    return "a signal";
  }
}

} // namespace velum::sim
