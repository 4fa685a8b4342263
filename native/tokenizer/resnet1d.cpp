#include "hitmm/tokenizer/resnet1d.h"

#include <torch/nn/functional/activation.h>

namespace hitmm {

ResBlock1dImpl::ResBlock1dImpl(int64_t width, int64_t dilation) {
  conv1 = register_module(
      "conv1", torch::nn::Conv1d(
                   torch::nn::Conv1dOptions(width, width, 3).dilation(dilation).padding(dilation)));
  conv2 = register_module("conv2", torch::nn::Conv1d(torch::nn::Conv1dOptions(width, width, 1)));
}

torch::Tensor ResBlock1dImpl::forward(const torch::Tensor& x) {
  auto h = conv1->forward(torch::relu(x));
  h = conv2->forward(torch::relu(h));
  return x + h;
}

ResNet1dImpl::ResNet1dImpl(int64_t width, int64_t depth, int64_t dilation_growth_rate) {
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < depth; ++i) {
    int64_t dilation = 1;
    for (int64_t k = 0; k < depth - 1 - i; ++k) dilation *= dilation_growth_rate;
    blocks->push_back(ResBlock1d(width, dilation));
  }
}

torch::Tensor ResNet1dImpl::forward(torch::Tensor x) {
  for (const auto& block : *blocks) x = block->as<ResBlock1d>()->forward(x);
  return x;
}

}  // namespace hitmm
