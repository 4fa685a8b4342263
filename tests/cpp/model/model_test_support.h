// Helpers shared by the model-layer tests.
#pragma once
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "../test_errors.h"

namespace hitmm {

// A [n] int64 tensor holding `values`.
inline torch::Tensor longs(std::initializer_list<int64_t> values) {
  std::vector<int64_t> v(values);
  return torch::from_blob(v.data(), {static_cast<int64_t>(v.size())}, torch::kLong).clone();
}

}  // namespace hitmm
