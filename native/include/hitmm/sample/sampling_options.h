// The sampling knobs of generation and editing (the mask sampler's and the residual sampler's),
// with the defaults the CLI, Python and the add-on share.
#pragma once
#include <cstdint>

namespace hitmm {

// The residual guidance scale is the bundled model's best on the val split (bench/results/sampling_knobs.md).
struct SamplingOptions {
  int64_t iterations = 12;     // TMT iterations I, [1, 100]
  double cfg_tmt = 2.0;        // base-layer guidance scale, [0, 50]
  double cfg_trt = 3.0;        // residual-layer guidance scale, [0, 50]
  double temperature = 1.0;    // [0, 10]; 0 = argmax
  int64_t top_k = 0;           // [0, n_codes]; 0 = all codes
  double choice_noise = 0.0;   // [0, 50]: Gumbel noise on the remasking scores (mask_sampler.h)
  void validate() const;       // InvalidArgument naming the field and its range
};

}  // namespace hitmm
