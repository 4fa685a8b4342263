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

void bind_motion(py::module_& m);
void bind_pipeline(py::module_& m);

}  // namespace hitmm::py_bind
