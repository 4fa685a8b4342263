// The residual layers with the TRT: one guided pass per layer q = 1 .. top_layer() of its config,
// each conditioned on the layers below it (MoMask style); layers above stay -1 (absent).
//   base [B, 2n] (codes at real positions) -> tokens [B, 2n, Q] int64, -1 at pads
// Where `editable` is false the known codes of every layer are kept (temporal editing).
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include "hitmm/model/trt.h"
#include "hitmm/sample/mask_sampler.h"

namespace hitmm {

// cond [B, Dt]; lengths [B]; base [B, 2n]; known [B, 2n, Q] int64 (read where not editable; may
// be undefined when everything is editable); editable [B, 2n] bool. Uses options.cfg_trt,
// temperature and top_k.
at::Tensor sample_residual_layers(Trt& trt, const at::Tensor& cond, const at::Tensor& lengths,
                                  const at::Tensor& base, const at::Tensor& known,
                                  const at::Tensor& editable, const SamplingOptions& options,
                                  const at::Generator& generator, const at::Tensor& swap = {});

}  // namespace hitmm
