// Dilated 1-D residual stack used by the tokenizer's encoder and decoder stages.
// Block i of `depth`: x + conv2(relu(conv1(relu(x)))), conv1 kernel 3 with dilation
// rate^(depth - 1 - i) (9, 3, 1 for depth 3, rate 3) and matching padding, conv2 kernel 1.
// Shapes are preserved: [B, width, T] -> [B, width, T].
#pragma once
#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/pimpl.h>

namespace hitmm {

class ResBlock1dImpl : public torch::nn::Module {
 public:
  ResBlock1dImpl(int64_t width, int64_t dilation);
  torch::Tensor forward(const torch::Tensor& x);  // [B, width, T] -> [B, width, T]

  torch::nn::Conv1d conv1{nullptr};  // kernel 3, dilated
  torch::nn::Conv1d conv2{nullptr};  // kernel 1
};
TORCH_MODULE(ResBlock1d);

class ResNet1dImpl : public torch::nn::Module {
 public:
  ResNet1dImpl(int64_t width, int64_t depth, int64_t dilation_growth_rate);
  torch::Tensor forward(torch::Tensor x);  // [B, width, T] -> [B, width, T]

  torch::nn::ModuleList blocks;  // of ResBlock1d, largest dilation first
};
TORCH_MODULE(ResNet1d);

}  // namespace hitmm
