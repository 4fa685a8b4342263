// _hitmm: the native core of the hitmm Python package.
#include <ATen/ATen.h>

#include "bindings.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/runtime.h"
#include "hitmm/sample/mask_sampler.h"

namespace hitmm::py_bind {

py::array tensor_to_numpy(const at::Tensor& tensor) {
  auto* owned = new at::Tensor(tensor.to(at::kFloat).contiguous());
  py::capsule base(owned, [](void* p) { delete static_cast<at::Tensor*>(p); });
  std::vector<py::ssize_t> shape(owned->sizes().begin(), owned->sizes().end());
  std::vector<py::ssize_t> strides;
  for (auto s : owned->strides()) strides.push_back(s * static_cast<py::ssize_t>(sizeof(float)));
  return py::array(py::dtype::of<float>(), shape, strides, owned->data_ptr<float>(), base);
}

at::Tensor numpy_to_tensor(const py::object& object, const char* name) {
  py::array_t<float, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(object);
  } catch (const py::error_already_set&) {
    array = {};
  }
  if (!array) throw InvalidArgument(std::string(name) + " must be a numeric array");
  std::vector<int64_t> shape(array.shape(), array.shape() + array.ndim());
  return at::from_blob(const_cast<float*>(array.data()), shape, at::kFloat).clone();
}

}  // namespace hitmm::py_bind

PYBIND11_MODULE(_hitmm, m) {
  namespace py = pybind11;
  m.doc() = "hitmm native core: two-person interactions (motion layer, io, conversion, the Pipeline)";
  m.attr("__version__") = "0.1.0";

  static py::exception<hitmm::Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hitmm::Cancelled& e) {
      cancelled(e.what());
    } catch (const hitmm::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const hitmm::FormatError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const hitmm::IoError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const hitmm::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  hitmm::init_runtime();
  m.def("set_num_threads", &hitmm::set_num_threads, py::arg("n"),
        "Sets libtorch's intra-op thread count (n >= 1).");
  m.def("num_threads", &hitmm::num_threads, "libtorch's intra-op thread count.");
  const hitmm::SamplingOptions defaults;
  m.attr("SAMPLING_DEFAULTS") = py::dict(
      py::arg("iterations") = defaults.iterations, py::arg("cfg_tmt") = defaults.cfg_tmt,
      py::arg("cfg_trt") = defaults.cfg_trt, py::arg("temperature") = defaults.temperature,
      py::arg("top_k") = defaults.top_k, py::arg("choice_noise") = defaults.choice_noise);
  hitmm::py_bind::bind_motion(m);
  hitmm::py_bind::bind_pipeline(m);
}
