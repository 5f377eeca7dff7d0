#include "app/interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace regrip::app {

namespace {
std::atomic<bool> g_flag{false};
void onSignal(int sig) {
  if (g_flag.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  const char msg[] = "\nregrip: interrupted; finishing the current step (press again to stop at once)\n";
  [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_flag = false;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& InterruptGuard::flag() { return g_flag; }

}  // namespace regrip::app
