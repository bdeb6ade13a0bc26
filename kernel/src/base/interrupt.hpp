// SIGINT and SIGTERM: the time loop checkpoints and exits 130 at the next batch; work before
// the loop (building the scene) stops at its next check with Interrupted, also exit 130.
#pragma once
#include <stdexcept>

namespace shearcell {

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void install_interrupt_handlers();
bool interrupt_requested();
// Throws Interrupted (naming `where`) once a signal has arrived.
void check_interrupt(const char* where);

}  // namespace shearcell
