// hitmm bench sequence: how long interactions scale. For each total length, one sequence of
// segment_seconds-long prompts (cycling through `texts`) is generated (sample/sequence.h) and
// timed; printed per length: segments, seconds, seconds per generated second, the process's
// resident and peak memory after it, and the mean seam jerk ratio at the segment borders.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/sample/sampling_options.h"

namespace hitmm {

struct SequenceBenchmarkOptions {
  std::string model_dir;                      // empty = the bundled model
  std::vector<double> lengths{10, 30, 60, 120};  // seconds of interaction
  double segment_seconds = 5.0;
  std::vector<std::string> texts{"two people shake hands", "they walk side by side",
                                 "one person waves, the other waves back", "two people hug",
                                 "they talk to each other"};
  uint64_t seed = 0;
  SamplingOptions sampling;
  void validate() const;  // InvalidArgument naming the field
};

struct SequenceBenchmarkRow {
  double length_s = 0;
  int64_t segments = 0, frames = 0;
  double seconds = 0, seconds_per_second = 0;
  double rss_mb = 0, peak_rss_mb = 0;
  double seam_jerk_ratio = 0;
  bool deterministic = true;  // the shortest length generated twice gives the same joints
};

std::vector<SequenceBenchmarkRow> benchmark_sequences(const SequenceBenchmarkOptions& o);
std::string format_sequence_benchmark(const std::vector<SequenceBenchmarkRow>& rows);

}  // namespace hitmm
