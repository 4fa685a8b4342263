#include "hitmm/core/tensor_checks.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

std::string sizes_string(const std::vector<int64_t>& sizes, bool any_allowed) {
  std::string s = "[";
  for (size_t i = 0; i < sizes.size(); ++i) {
    s += i ? ", " : "";
    s += (any_allowed && sizes[i] < 0) ? "*" : std::to_string(sizes[i]);
  }
  return s + "]";
}

}  // namespace

std::string shape_string(const at::Tensor& t) {
  if (!t.defined()) return "an undefined tensor";
  return sizes_string(t.sizes().vec(), false);
}

void expect_shape(const at::Tensor& t, const std::vector<int64_t>& expected, const std::string& name) {
  bool ok = t.defined() && t.dim() == static_cast<int64_t>(expected.size());
  for (size_t i = 0; ok && i < expected.size(); ++i) {
    ok = expected[i] < 0 || t.size(static_cast<int64_t>(i)) == expected[i];
  }
  if (!ok) {
    throw InvalidArgument(name + " must have shape " + sizes_string(expected, true) + ", got " +
                          shape_string(t));
  }
}

void expect_finite(const at::Tensor& t, const std::string& name) {
  if (t.is_floating_point() && !at::isfinite(t).all().item<bool>()) {
    throw InvalidArgument(name + " holds NaN or infinite values");
  }
}

}  // namespace hitmm
