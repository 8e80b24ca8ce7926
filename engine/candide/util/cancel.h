#pragma once
// A cancellation flag shared between the thread that runs long work and the one that may
// stop it (the GUI's Esc, a signal handler). Checked between evaluations, so a request
// takes effect within one frame's work at most.
#include <atomic>

namespace candide {

class CancelToken {
 public:
  void request() { requested_.store(true, std::memory_order_relaxed); }
  void reset() { requested_.store(false, std::memory_order_relaxed); }
  bool requested() const { return requested_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> requested_{false};
};

inline bool cancelled(const CancelToken* t) { return t != nullptr && t->requested(); }

}  // namespace candide
