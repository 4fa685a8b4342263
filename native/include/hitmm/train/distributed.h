// Data-parallel training on libtorch's own distributed engine: c10d's ProcessGroupGloo with a
// TCPStore rendezvous, configured the way torchrun configures a job.
//
//   RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT (or --rank, --world-size, --master-addr,
//   --master-port): rank 0 hosts the store on MASTER_ADDR:MASTER_PORT, every rank connects.
//
// Every rank builds the same global batch order and computes only its own rows of each batch
// (rows [rank * B / W, (rank + 1) * B / W)); all random draws that decide a whole batch (masks,
// condition dropout, quantizer dropout, code resets) are made for the global batch on every rank
// from the same generator, so a run with W ranks follows the one-process trajectory within
// floating-point tolerance (code resets only up to how ties between identical codes fall; dropout inside the networks draws per rank, so with dropout > 0 the
// trajectories agree in distribution only). Gradients are summed over ranks in buckets, each
// bucket's all-reduce started from a gradient hook as soon as the bucket is complete, so
// communication overlaps the rest of the backward pass. A peer that dies or stops answering makes
// every collective fail within `timeout_seconds` with a CommunicationError; nobody hangs.
#pragma once
#include <cstdint>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include <torch/types.h>

#include "hitmm/tokenizer/quantizer.h"

namespace hitmm {

struct DistOptions {
  int64_t rank = 0;
  int64_t world_size = 1;
  std::string master_addr = "127.0.0.1";
  int64_t master_port = 29500;
  double timeout_seconds = 120.0;

  bool distributed() const { return world_size > 1; }
  void validate() const;  // InvalidArgument naming the field and its range
  // The torchrun environment variables where set (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT,
  // HITMM_DIST_TIMEOUT); InvalidArgument naming the variable when one is not a number.
  static DistOptions from_environment();
};

// This rank's rows of a global batch of `batch` rows; InvalidArgument unless W divides batch.
struct Shard {
  int64_t begin = 0;
  int64_t end = 0;
  int64_t size() const { return end - begin; }
};
Shard batch_shard(int64_t batch, const DistOptions& options);

class ProcessGroup {
 public:
  // Connects to the other ranks (waits up to timeout_seconds for all of them). With world_size 1
  // nothing is opened and every collective is the identity.
  static std::shared_ptr<ProcessGroup> connect(const DistOptions& options);
  ~ProcessGroup();

  int64_t rank() const { return options_.rank; }
  int64_t world_size() const { return options_.world_size; }
  bool is_main() const { return options_.rank == 0; }
  const DistOptions& options() const { return options_; }

  // In place, every rank gets the sum. CommunicationError when a peer is gone.
  void all_reduce_sum(torch::Tensor& tensor);
  // Rows of every rank concatenated in rank order: [N_r, ...] -> [sum N_r, ...] (equal N_r).
  torch::Tensor all_gather_rows(const torch::Tensor& rows);
  void barrier();

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  explicit ProcessGroup(const DistOptions& options);
  DistOptions options_;
  std::unique_ptr<Impl> impl_;
};

// Logged values summed over the ranks, in place (a collective: every rank calls it); with
// average_from = k the values from index k on are averaged instead (per-rank means).
void sum_over_ranks(ProcessGroup& group, std::vector<std::pair<std::string, double>>& values,
                    size_t average_from = SIZE_MAX);

// True when this rank or any other wants to stop (a wall-time limit is reached on one clock, say),
// so that every rank leaves its training loop at the same step.
bool agreed_stop(ProcessGroup& group, bool stop_here);

// Sums the gradients of `parameters` over the ranks during backward: buckets of about
// bucket_megabytes, filled in reverse registration order, each all-reduced asynchronously once
// its last gradient has arrived (buckets are started in a fixed order, the same on every rank).
// Usage per step: arm(); loss.backward(); finish();  — finish() waits and writes the sums into
// .grad (a parameter without a gradient this step counts as zeros).
class GradientReducer {
 public:
  GradientReducer(std::shared_ptr<ProcessGroup> group, std::vector<torch::Tensor> parameters,
                  double bucket_megabytes = 4.0);
  ~GradientReducer();
  void arm();
  void finish();
  int64_t buckets() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

// The quantizers' view of the group (tokenizer/quantizer.h): its sums and its gathers of rows.
std::shared_ptr<CodebookCollectives> codebook_collectives(std::shared_ptr<ProcessGroup> group);

}  // namespace hitmm
