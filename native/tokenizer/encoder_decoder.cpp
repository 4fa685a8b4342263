#include "hitmm/tokenizer/encoder_decoder.h"

namespace hitmm {

namespace {

torch::nn::Conv1d conv3(int64_t in, int64_t out) {
  return torch::nn::Conv1d(torch::nn::Conv1dOptions(in, out, 3).padding(1));
}

}  // namespace

EncoderStageImpl::EncoderStageImpl(const ConvConfig& c) {
  conv = register_module(
      "conv",
      torch::nn::Conv1d(torch::nn::Conv1dOptions(c.width, c.width, 4).stride(2).padding(1)));
  resnet = register_module("resnet", ResNet1d(c.width, c.depth, c.dilation_growth_rate));
}

torch::Tensor EncoderStageImpl::forward(const torch::Tensor& x) {
  return resnet->forward(conv->forward(x));
}

DecoderStageImpl::DecoderStageImpl(const ConvConfig& c) {
  resnet = register_module("resnet", ResNet1d(c.width, c.depth, c.dilation_growth_rate));
  conv = register_module("conv", conv3(c.width, c.width));
}

torch::Tensor DecoderStageImpl::forward(const torch::Tensor& x) {
  auto h = resnet->forward(x);
  h = h.repeat_interleave(2, /*dim=*/2);  // [B, width, n] -> [B, width, 2n], nearest
  return conv->forward(h);
}

EncoderImpl::EncoderImpl(const ConvConfig& c, int64_t input_dim, int64_t code_dim) {
  c.validate();
  conv_in = register_module("conv_in", conv3(input_dim, c.width));
  stages = register_module("stages", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.down_t; ++i) stages->push_back(EncoderStage(c));
  conv_out = register_module("conv_out", conv3(c.width, code_dim));
}

torch::Tensor EncoderImpl::forward(const torch::Tensor& x) {
  auto h = torch::relu(conv_in->forward(x));
  for (const auto& stage : *stages) h = stage->as<EncoderStage>()->forward(h);
  return conv_out->forward(h);
}

DecoderImpl::DecoderImpl(const ConvConfig& c, int64_t output_dim, int64_t code_dim) {
  c.validate();
  conv_in = register_module("conv_in", conv3(code_dim, c.width));
  stages = register_module("stages", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.down_t; ++i) stages->push_back(DecoderStage(c));
  conv_mid = register_module("conv_mid", conv3(c.width, c.width));
  conv_out = register_module("conv_out", conv3(c.width, output_dim));
}

torch::Tensor DecoderImpl::forward(const torch::Tensor& z) {
  auto h = torch::relu(conv_in->forward(z));
  for (const auto& stage : *stages) h = stage->as<DecoderStage>()->forward(h);
  return conv_out->forward(torch::relu(conv_mid->forward(h)));
}

}  // namespace hitmm
