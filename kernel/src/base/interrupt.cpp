#include "base/interrupt.hpp"

#include <csignal>
#include <string>

namespace shearcell {

namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_interrupted != 0; }

void check_interrupt(const char* where) {
  if (g_interrupted) throw Interrupted(std::string("interrupted while ") + where + "; nothing written");
}

}  // namespace shearcell
