// "[2, 77]": a tensor's shape for error messages (private to the text layer).
#pragma once
#include <torch/types.h>

#include <string>

namespace hitmm::text_detail {

inline std::string shape_string(const torch::Tensor& t) {
  std::string s = "[";
  for (int64_t d = 0; d < t.dim(); ++d) s += (d ? ", " : "") + std::to_string(t.size(d));
  return s + "]";
}

}  // namespace hitmm::text_detail
