// Argument checks shared by the public entry points: a failed check throws InvalidArgument with a
// message naming the argument, the expected shape and the shape given.
#pragma once
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

// "[2, 30, 22, 3]" or "an undefined tensor".
std::string shape_string(const at::Tensor& t);
// expected: one entry per dimension, -1 = any size. min_first: the smallest first dimension.
void expect_shape(const at::Tensor& t, const std::vector<int64_t>& expected, const std::string& name);
// Throws InvalidArgument naming the argument when t holds NaN or infinity.
void expect_finite(const at::Tensor& t, const std::string& name);

}  // namespace hitmm
