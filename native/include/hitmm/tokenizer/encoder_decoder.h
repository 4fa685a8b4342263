// The tokenizer's convolutional encoder and decoder (channels-first, as Conv1d wants).
//
// Encoder: conv_in (262 -> width, k3) ReLU;
//          down_t x stages[i] = [conv (width, k4, stride 2, pad 1) -> resnet];
//          conv_out (width -> code_dim, k3).              [B, 262, T] -> [B, code_dim, T /
//          2^down_t]
// Decoder: conv_in (code_dim -> width, k3) ReLU;
//          down_t x stages[i] = [resnet -> nearest upsample x2 -> conv (width, k3)];
//          conv_mid (width, k3) ReLU conv_out (width -> 262, k3).
//                                                         [B, code_dim, n] -> [B, 262, n *
//                                                         2^down_t]
// T must be a multiple of 2^down_t (RvqVae pads); every k3 convolution pads by 1.
#pragma once
#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/pimpl.h>

#include "hitmm/tokenizer/resnet1d.h"
#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

class EncoderStageImpl : public torch::nn::Module {
 public:
  explicit EncoderStageImpl(const ConvConfig& conv_config);
  torch::Tensor forward(const torch::Tensor& x);  // [B, width, T] -> [B, width, T / 2]

  torch::nn::Conv1d conv{nullptr};
  ResNet1d resnet{nullptr};
};
TORCH_MODULE(EncoderStage);

class DecoderStageImpl : public torch::nn::Module {
 public:
  explicit DecoderStageImpl(const ConvConfig& conv_config);
  torch::Tensor forward(const torch::Tensor& x);  // [B, width, n] -> [B, width, 2n]

  ResNet1d resnet{nullptr};
  torch::nn::Conv1d conv{nullptr};
};
TORCH_MODULE(DecoderStage);

class EncoderImpl : public torch::nn::Module {
 public:
  EncoderImpl(const ConvConfig& conv_config, int64_t input_dim, int64_t code_dim);
  torch::Tensor forward(
      const torch::Tensor& x);  // [B, input_dim, T] -> [B, code_dim, T / 2^down_t]

  torch::nn::Conv1d conv_in{nullptr};
  torch::nn::ModuleList stages;  // of EncoderStage
  torch::nn::Conv1d conv_out{nullptr};
};
TORCH_MODULE(Encoder);

class DecoderImpl : public torch::nn::Module {
 public:
  DecoderImpl(const ConvConfig& conv_config, int64_t output_dim, int64_t code_dim);
  torch::Tensor forward(
      const torch::Tensor& z);  // [B, code_dim, n] -> [B, output_dim, n * 2^down_t]

  torch::nn::Conv1d conv_in{nullptr};
  torch::nn::ModuleList stages;  // of DecoderStage
  torch::nn::Conv1d conv_mid{nullptr};
  torch::nn::Conv1d conv_out{nullptr};
};
TORCH_MODULE(Decoder);

}  // namespace hitmm
