// Model calls on a thread budget. Each call (generate, edit, a sequence) runs on ONE intra-op
// thread unless a count is pinned (set_num_threads, HITMM_NUM_THREADS, --threads), and at most
// cores / budget calls run at once; more callers wait their turn. So calls never spin OpenMP teams
// against each other or against other work on the machine (a two-thread team sharing a core with
// a busy process waits at every barrier for its descheduled member: 7x slower, measured), and the
// result of a seed never depends on the machine's load (bench/results/threading.md).
#pragma once

namespace hitmm {

// While it lives, this thread's calls run on the budget; nested sessions (a sequence's windows)
// share the outermost one's slot.
class ComputeSession {
 public:
  ComputeSession();
  ~ComputeSession();
  ComputeSession(const ComputeSession&) = delete;
  ComputeSession& operator=(const ComputeSession&) = delete;
  int threads() const { return threads_; }

 private:
  int threads_ = 1;
  int previous_ = 1;
  bool outermost_ = false;
};

// The intra-op threads of one model call: the pinned count, else 1.
int call_threads();
// How many model calls may run at once: the cores this process may use / call_threads(), >= 1.
int concurrent_calls();

}  // namespace hitmm
