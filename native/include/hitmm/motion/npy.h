// NumPy .npy files (format 1.0-3.0): float32 or float64, little-endian, C order.
#pragma once
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

// Reads an array as float32 (float64 is converted). Raises FormatError naming the file for a
// bad magic, header, dtype (only '<f4' and '<f8' are allowed), Fortran order, or a data size that
// does not match the shape; IoError when the file cannot be read.
at::Tensor read_npy(const std::string& path);
// As read_npy, and checks the number of dimensions and every dimension given as >= 0 in `shape`
// (-1 = any), e.g. {-1, 262}; a mismatch is a FormatError naming the expected and found shapes.
at::Tensor read_npy(const std::string& path, const std::vector<int64_t>& shape);
// Writes float32 (the tensor is converted to contiguous float32 first); atomically.
void write_npy(const std::string& path, const at::Tensor& array);

}  // namespace hitmm
