// The termination-signal cleanup of temporaries (see temporary_files.h). The handler may only make
// async-signal-safe calls, so the registry is a fixed table of path buffers guarded by lock-free
// atomics: a slot's path is written before its flag is set, and the handler reads only flagged slots.
#include "core/temporary_files.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>
#include <mutex>

namespace cglab {

namespace {

constexpr int kSlots = 16;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

struct Slot {
  std::atomic<bool> used{false};
  char path[PATH_MAX + 1] = {};
};
Slot slots[kSlots];
std::mutex slots_mutex;  // between threads that register; never taken by the handler
struct sigaction previous_actions[3];

static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads these flags");
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads these counters");

// While TerminationSignalsBlocked is alive anywhere: a signal that another thread (a pool worker,
// a driver's thread) takes is held here and raised again when the last one ends.
std::atomic<int> deferring{0};
std::atomic<int> deferred_signal{0};

void remove_temporaries_and_reraise(int signal_number) {
  if (deferring.load() > 0) {
    deferred_signal.store(signal_number);
    // The block may have ended meanwhile; if so, whoever takes the signal first handles it.
    if (deferring.load() > 0 || deferred_signal.exchange(0) == 0) return;
  }
  for (Slot& slot : slots)
    if (slot.used.load(std::memory_order_acquire)) ::unlink(slot.path);
  for (int i = 0; i < 3; ++i)
    if (kSignals[i] == signal_number) ::sigaction(signal_number, &previous_actions[i], nullptr);
  // Blocked while this handler runs; delivered to the previous disposition (by default, death by
  // this signal, so the parent sees how the process ended) as soon as the handler returns.
  ::raise(signal_number);
}

void install_handlers() {
  for (int i = 0; i < 3; ++i) {
    ::sigaction(kSignals[i], nullptr, &previous_actions[i]);
    if (previous_actions[i].sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring it
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    for (int s : kSignals) sigaddset(&action.sa_mask, s);
    ::sigaction(kSignals[i], &action, nullptr);
  }
}

sigset_t termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kSignals) sigaddset(&set, s);
  return set;
}

}  // namespace

TerminationSignalsBlocked::TerminationSignalsBlocked() {
  const sigset_t set = termination_signals();
  pthread_sigmask(SIG_BLOCK, &set, &saved_);
  deferring.fetch_add(1);
}

TerminationSignalsBlocked::~TerminationSignalsBlocked() {
  const bool last = deferring.fetch_sub(1) == 1;
  pthread_sigmask(SIG_SETMASK, &saved_, nullptr);  // a signal pending for this thread comes now
  if (last)
    if (const int held = deferred_signal.exchange(0)) ::raise(held);
}

int register_temporary(const std::string& path) {
  static std::once_flag installed;
  std::call_once(installed, install_handlers);
  if (path.size() > PATH_MAX) return -1;
  const std::lock_guard lock(slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (slots[i].used.load(std::memory_order_relaxed)) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].used.store(true, std::memory_order_release);
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  const std::lock_guard lock(slots_mutex);
  slots[slot].used.store(false, std::memory_order_release);
}

}  // namespace cglab
