// `hitmm bench generate`: how fast text becomes an Interaction on this machine.
//   AITS (average inference time per sentence) over `repeats` prompts of `frames` frames, split by
//   stage (text, tmt iterations, trt, decode = RVQ decoder + placement, joints = features ->
//   joints + rotations + contacts, refine = contact refinement),
//   cold start (load the model + first generate), peak resident memory, throughput for several
//   variation counts, and the TMT's achieved GFLOP/s (FLOPs estimated from its config) beside a
//   1024 x 1024 float32 matmul measured in the same run. Not a test: it prints and records.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hitmm {

struct GenerationBenchmarkOptions {
  std::string model_dir;           // a trained model; empty = random weights of `config`
  std::string config = "default";  // with random weights: default or paper
  int64_t frames = 121;            // 4 s at 30 fps
  int64_t repeats = 10;
  std::vector<int64_t> variations{1, 4, 16};
};

struct GenerationBenchmarkResult {
  std::string label;               // model folder or "random <config>"
  int64_t frames = 0;
  int64_t repeats = 0;
  double load_seconds = 0.0;
  double cold_start_seconds = 0.0; // load + first generate
  double aits_seconds = 0.0;
  std::vector<std::pair<std::string, double>> stage_seconds;  // mean per stage
  double peak_rss_mb = 0.0;
  double matmul_gflops = 0.0;
  double tmt_gflops = 0.0;         // estimated TMT FLOPs / TMT stage time
  std::vector<std::pair<int64_t, double>> interactions_per_second;  // per variation count

  std::string to_json() const;
};

GenerationBenchmarkResult benchmark_generation(const GenerationBenchmarkOptions& options);

}  // namespace hitmm
