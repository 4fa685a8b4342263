// Shared pieces of the _hitmm module: tensor <-> numpy without copying, one bind_* per area.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <ATen/core/Tensor.h>

namespace hitmm::py_bind {

namespace py = pybind11;

// A float32 numpy array viewing the tensor's memory; the array's base is a capsule that keeps the
// tensor (and so its storage) alive. The tensor is made contiguous float32 first.
py::array tensor_to_numpy(const at::Tensor& tensor);
// A float32 tensor copied from any numeric numpy array (or nested sequence).
at::Tensor numpy_to_tensor(const py::object& array, const char* name);

// A Python int in [lo, hi] as int64; ValueError (InvalidArgument) naming the argument when it is
// not an integer or lies outside the range, however large it is.
int64_t int_arg(const py::handle& value, const char* name, int64_t lo, int64_t hi);
// A seed in [0, 2^63-1] (hitmm::max_seed).
uint64_t seed_arg(const py::handle& value);
// A Python str as UTF-8; ValueError naming the argument for a lone surrogate or another type.
std::string text_arg(const py::handle& value, const char* name);

// A path argument as the bytes the file system gets (see FsPath); ValueError for another type.
std::string path_arg(const py::handle& value);
// A file system path argument: a str (any, lone surrogates included: os.fsencode's bytes, as Python
// itself opens it), bytes or os.PathLike.
struct FsPath {
  std::string value;
};

void bind_motion(py::module_& m);
void bind_pipeline(py::module_& m);

}  // namespace hitmm::py_bind

namespace pybind11::detail {

// Loads FsPath through PyUnicode_FSConverter; another type is a ValueError (InvalidArgument).
template <>
struct type_caster<hitmm::py_bind::FsPath> {
  PYBIND11_TYPE_CASTER(hitmm::py_bind::FsPath, const_name("os.PathLike"));
  bool load(handle src, bool convert);
  static handle cast(const hitmm::py_bind::FsPath& path, return_value_policy, handle);
};

}  // namespace pybind11::detail
