#pragma once
// Ctrl-C for long offline work: the first SIGINT/SIGTERM sets a flag that loops
// and planners poll, so the work stops between transactions and the store keeps
// its last commit; a second one ends the process at once (the store is still
// intact: SQLite rolls back an open transaction on the next open).
#include <atomic>

namespace regrip::app {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static const std::atomic<bool>& flag();
  static bool interrupted() { return flag().load(); }
};

}  // namespace regrip::app
