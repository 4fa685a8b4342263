// _hitmm: the native core of the hitmm Python package.
#include <ATen/ATen.h>

#include <cstring>

#include "bindings.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/compute_session.h"
#include "hitmm/core/runtime.h"
#include "hitmm/sample/mask_sampler.h"
#include "hitmm/sample/pipeline.h"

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

int64_t int_arg(const py::handle& value, const char* name, int64_t lo, int64_t hi) {
  const std::string range = " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!PyLong_Check(value.ptr())) {
    throw InvalidArgument(std::string(name) + " must be an integer in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], not " + std::string(py::str(value.get_type().attr("__name__"))));
  }
  int overflow = 0;
  const long long n = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0 || n < lo || n > hi) throw InvalidArgument(std::string(name) + " = " + std::string(py::str(value)) + range);
  return n;
}

uint64_t seed_arg(const py::handle& value) {
  return static_cast<uint64_t>(int_arg(value, "seed", 0, static_cast<int64_t>(max_seed)));
}

}  // namespace hitmm::py_bind

namespace pybind11::detail {

bool type_caster<hitmm::py_bind::FsPath>::load(handle src, bool) {
  value.value = hitmm::py_bind::path_arg(src);
  return true;
}

handle type_caster<hitmm::py_bind::FsPath>::cast(const hitmm::py_bind::FsPath& path, return_value_policy, handle) {
  return PyUnicode_DecodeFSDefaultAndSize(path.value.data(), static_cast<Py_ssize_t>(path.value.size()));
}

}  // namespace pybind11::detail

namespace hitmm::py_bind {

std::string path_arg(const py::handle& value) {
  if (!PyUnicode_Check(value.ptr()) && !PyBytes_Check(value.ptr()) && !PyObject_HasAttrString(value.ptr(), "__fspath__")) {
    throw InvalidArgument("a path must be a str, bytes or os.PathLike, not " +
                          std::string(py::str(value.get_type().attr("__name__"))));
  }
  PyObject* bytes = nullptr;
  if (!PyUnicode_FSConverter(value.ptr(), &bytes)) {
    PyErr_Clear();
    throw InvalidArgument("a path could not be encoded for the file system (os.fsencode failed)");
  }
  const auto owned = py::reinterpret_steal<py::object>(bytes);
  return std::string(PyBytes_AS_STRING(bytes), static_cast<size_t>(PyBytes_GET_SIZE(bytes)));
}

std::string text_arg(const py::handle& value, const char* name) {
  if (!PyUnicode_Check(value.ptr())) {
    throw InvalidArgument(std::string(name) + " must be a str, not " + std::string(py::str(value.get_type().attr("__name__"))));
  }
  Py_ssize_t size = 0;
  const char* utf8 = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (utf8 == nullptr) {
    PyErr_Clear();
    throw InvalidArgument(std::string(name) + ": not encodable as UTF-8 (a lone surrogate?); UTF-8 text is required");
  }
  return std::string(utf8, static_cast<size_t>(size));
}

}  // namespace hitmm::py_bind

namespace {

// An error message may hold a file name that is not UTF-8 (a path given as bytes, or as a str
// with lone surrogates): decoded as Python decodes file names, so the message shows the name the
// caller gave.
void set_error(PyObject* type, const char* what) {
  PyObject* message = PyUnicode_DecodeUTF8(what, static_cast<Py_ssize_t>(std::strlen(what)), "surrogateescape");
  if (message == nullptr) {
    PyErr_Clear();
    PyErr_SetString(type, "(an error whose message could not be decoded)");
    return;
  }
  PyErr_SetObject(type, message);
  Py_DECREF(message);
}

}  // namespace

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
      set_error(PyExc_ValueError, e.what());
    } catch (const hitmm::FormatError& e) {
      set_error(PyExc_ValueError, e.what());
    } catch (const hitmm::IoError& e) {
      set_error(PyExc_RuntimeError, e.what());
    } catch (const hitmm::Error& e) {
      set_error(PyExc_RuntimeError, e.what());
    }
  });

  hitmm::init_runtime();
  m.def("set_num_threads",
        [](const py::object& n) {
          hitmm::set_num_threads(static_cast<int>(hitmm::py_bind::int_arg(n, "n", 1, hitmm::max_threads)));
        },
        py::arg("n"),
        "Pins the threads of each model call to n in [1, 1024] (ValueError otherwise). By default each "
        "call runs on one thread, and as many calls as there are cores run at once: a seed's result "
        "then never depends on the machine's load.");
  m.def("num_threads", &hitmm::call_threads, "The threads each model call runs on (1 unless pinned).");
  const hitmm::SamplingOptions defaults;
  m.attr("SAMPLING_DEFAULTS") = py::dict(
      py::arg("iterations") = defaults.iterations, py::arg("cfg_tmt") = defaults.cfg_tmt,
      py::arg("cfg_trt") = defaults.cfg_trt, py::arg("temperature") = defaults.temperature,
      py::arg("top_k") = defaults.top_k, py::arg("choice_noise") = defaults.choice_noise);
  hitmm::py_bind::bind_motion(m);
  hitmm::py_bind::bind_pipeline(m);
}
