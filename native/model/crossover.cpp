#include "hitmm/model/crossover.h"

#include <ATen/ATen.h>

#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

// [B] bool -> a mask broadcastable over [B, n, ...] of `dims` dimensions.
at::Tensor per_sample(const at::Tensor& flags, int64_t dims) {
  auto shape = std::vector<int64_t>(static_cast<size_t>(dims), 1);
  shape[0] = flags.size(0);
  return flags.reshape(shape);
}

// Positions t < n_b of [B, n, ...]: [B, n, 1, ...] bool.
at::Tensor time_mask(const at::Tensor& lengths, int64_t n, int64_t dims) {
  auto t = at::arange(n, lengths.options());                    // [n]
  auto real = t.unsqueeze(0).lt(lengths.unsqueeze(1));          // [B, n]
  auto shape = std::vector<int64_t>(static_cast<size_t>(dims), 1);
  shape[0] = real.size(0);
  shape[1] = n;
  return real.reshape(shape);
}

}  // namespace

void expect_lengths(const at::Tensor& lengths, int64_t batch, int64_t max_length,
                    const std::string& name) {
  if (!lengths.defined() || lengths.scalar_type() != at::kLong) {
    std::string dtype = lengths.defined() ? std::string(c10::toString(lengths.scalar_type())) + " " : "";
    throw InvalidArgument(name + " must be an int64 tensor of shape [" +
                          (batch < 0 ? std::string("B") : std::to_string(batch)) + "], got " + dtype +
                          shape_string(lengths));
  }
  expect_shape(lengths, {batch}, name);
  if (batch > 0 && (lengths.min().item<int64_t>() < 1 || lengths.max().item<int64_t>() > max_length)) {
    throw InvalidArgument(name + " must lie in [1, " + std::to_string(max_length) + "], got values in [" +
                          std::to_string(lengths.min().item<int64_t>()) + ", " +
                          std::to_string(lengths.max().item<int64_t>()) + "]");
  }
}

void expect_swap(const at::Tensor& swap, int64_t batch, const std::string& name) {
  if (!swap.defined()) return;
  if (swap.scalar_type() != at::kBool) {
    throw InvalidArgument(name + " must be a bool tensor of shape [" + std::to_string(batch) + "], got " +
                          std::string(c10::toString(swap.scalar_type())) + " " + shape_string(swap));
  }
  expect_shape(swap, {batch}, name);
}

at::Tensor crossover_merge(const at::Tensor& a, const at::Tensor& b, const at::Tensor& lengths,
                           double pad_value, const at::Tensor& swap) {
  if (!a.defined() || a.dim() < 2) {
    throw InvalidArgument("a must have shape [B, n, ...], got " + shape_string(a));
  }
  if (!b.defined() || b.sizes() != a.sizes()) {
    throw InvalidArgument("b must have the shape of a " + shape_string(a) + ", got " + shape_string(b));
  }
  const int64_t batch = a.size(0), n = a.size(1), dims = a.dim();
  expect_lengths(lengths, batch, n);
  expect_swap(swap, batch);
  auto first = a, second = b;
  if (swap.defined()) {
    auto s = per_sample(swap, dims);
    first = at::where(s, b, a);
    second = at::where(s, a, b);
  }
  auto shape = a.sizes().vec();
  shape[1] = 2 * n;
  auto merged = at::stack({first, second}, 2).reshape(shape);  // [B, n, 2, ...] -> [B, 2n, ...]
  auto pad = time_mask(2 * lengths, 2 * n, dims).logical_not();  // [B, 2n, 1, ...]
  return merged.masked_fill(pad, pad_value);
}

std::pair<at::Tensor, at::Tensor> crossover_split(const at::Tensor& merged, const at::Tensor& lengths,
                                                  double pad_value, const at::Tensor& swap) {
  if (!merged.defined() || merged.dim() < 2 || merged.size(1) % 2 != 0) {
    throw InvalidArgument("merged must have shape [B, 2n, ...] with an even second dimension, got " +
                          shape_string(merged));
  }
  const int64_t batch = merged.size(0), n = merged.size(1) / 2, dims = merged.dim();
  expect_lengths(lengths, batch, n);
  expect_swap(swap, batch);
  auto shape = merged.sizes().vec();
  shape[1] = n;
  shape.insert(shape.begin() + 2, 2);
  auto pairs = merged.reshape(shape);  // [B, 2n, ...] -> [B, n, 2, ...]
  auto first = pairs.select(2, 0), second = pairs.select(2, 1);  // [B, n, ...]
  auto a = first, b = second;
  if (swap.defined()) {
    auto s = per_sample(swap, dims);
    a = at::where(s, second, first);
    b = at::where(s, first, second);
  }
  auto pad = time_mask(lengths, n, dims).logical_not();
  return {a.masked_fill(pad, pad_value), b.masked_fill(pad, pad_value)};
}

at::Tensor interleaved_real_mask(const at::Tensor& lengths, int64_t n_tokens) {
  if (n_tokens < 2 || n_tokens % 2 != 0) {
    throw InvalidArgument("n_tokens must be even and >= 2, got " + std::to_string(n_tokens));
  }
  expect_lengths(lengths, -1, n_tokens / 2);
  auto pos = at::arange(n_tokens, lengths.options());          // [2n]
  return pos.unsqueeze(0).lt(2 * lengths.unsqueeze(1));       // [B, 2n]
}

}  // namespace hitmm
