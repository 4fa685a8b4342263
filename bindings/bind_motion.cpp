// Python bindings of the motion layer and the data-layer conversions: Interaction, io, BVH.
#include <pybind11/stl.h>

#include <ATen/ATen.h>

#include "bindings.h"
#include "hitmm/data/cmu_pair.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/motion/interaction_io.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm::py_bind {

namespace {

using release = py::call_guard<py::gil_scoped_release>;

Interaction make_interaction(const py::object& joints, const py::object& text_object, const py::object& seed_object,
                             double fps, const py::object& rotations, const py::object& contacts) {
  const std::string text = text_arg(text_object, "text");
  const int64_t seed = int_arg(seed_object, "seed", -1, static_cast<int64_t>(max_seed));
  at::Tensor j = numpy_to_tensor(joints, "joints");
  at::Tensor r = rotations.is_none() ? at::Tensor() : numpy_to_tensor(rotations, "rotations");
  at::Tensor c = contacts.is_none() ? at::Tensor() : numpy_to_tensor(contacts, "contacts");
  py::gil_scoped_release unlocked;
  Interaction out = Interaction::from_joints(j, text, seed, fps);
  if (r.defined()) out.rotations = r;
  if (c.defined()) out.contacts = c;
  out.validate();
  return out;
}

void bind_interaction(py::module_& m) {
  py::class_<Interaction>(m, "Interaction",
                          "Two persons, T frames, one world frame: metres, Y-up, floor at y=0.")
      .def(py::init(&make_interaction), py::arg("joints"), py::arg("text") = "",
           py::arg("seed") = -1, py::arg("fps") = 30.0, py::arg("rotations") = py::none(),
           py::arg("contacts") = py::none(),
           "From joints [2, T, 22, 3] (T >= 2); rotations [2, T, 22, 4] (w, x, y, z local) and "
           "contacts [2, T, 4] are recovered from the joints when not given.")
      .def_property_readonly("joints", [](const Interaction& i) { return tensor_to_numpy(i.joints); },
                             "float32 [2, T, 22, 3] joint positions (a view, not a copy)")
      .def_property_readonly("rotations",
                             [](const Interaction& i) { return tensor_to_numpy(i.rotations); },
                             "float32 [2, T, 22, 4] local quaternions (w, x, y, z)")
      .def_property_readonly("contacts",
                             [](const Interaction& i) { return tensor_to_numpy(i.contacts); },
                             "float32 [2, T, 4] foot contacts: l_ankle, l_foot, r_ankle, r_foot")
      .def_property_readonly("n_frames", &Interaction::n_frames)
      .def_readonly("fps", &Interaction::fps)
      .def_readonly("text", &Interaction::text)
      .def_readonly("seed", &Interaction::seed)
      .def_readonly("reading", &Interaction::reading,
                    "how the generator read text when it mapped or lacked words, e.g. "
                    "'\"two friends hug\" (embrace -> hug; unknown: old)'; '' otherwise")
      .def_property_readonly(
          "segments",
          [](const Interaction& i) {
            py::list out;
            for (const auto& s : i.segments) {
              py::dict d;
              d["text"] = s.text;
              d["first"] = s.first;
              d["end"] = s.end;
              d["persons"] = s.persons;
              out.append(d);
            }
            return out;
          },
          "a sequence's prompts in order: [{text, first, end, persons}], frames [first, end); [] otherwise")
      .def("offsets", [](const Interaction& i, int p) { return tensor_to_numpy(i.offsets(p)); },
           py::arg("person"), "Rest offsets [22, 3] of person 0 or 1 (median bone lengths).")
      .def("save_json", [](const Interaction& i, const FsPath& path) {
             save_interaction_json(i, path.value);
           }, py::arg("path"), release(), "Writes the JSON schema of the README (atomically).")
      .def("save_bvh", [](const Interaction& i, int person, const FsPath& path) {
             save_interaction_bvh(i, person, path.value);
           }, py::arg("person"), py::arg("path"), release(),
           "Writes one person (0 or 1) as a 22-joint BVH in the shared world frame.")
      .def("__repr__", [](const Interaction& i) {
        return "<hitmm.Interaction " + std::to_string(i.n_frames()) + " frames at " +
               std::to_string(i.fps) + " fps: '" + i.text + "'>";
      });

  m.def("load_json", [](const FsPath& path) { return load_interaction_json(path.value); }, py::arg("path"), release(),
        "Reads an Interaction saved as JSON.");
  m.def("interaction_to_json", &interaction_to_json, py::arg("interaction"), release(),
        "The Interaction as JSON text (the schema of save_json, the same text it writes).");
  m.def("interaction_from_json", &interaction_from_json, py::arg("text"),
        py::arg("source_name") = "JSON text", release(),
        "Reads an Interaction from JSON text (the schema of save_json); source_name names the "
        "text in error messages.");
  m.def("convert_pair", [](const FsPath& bvh1, const FsPath& bvh2, double fps,
                           double metres_per_unit, bool skip_first_frame, const py::object& text) {
          CmuPairOptions o;
          o.fps = fps;
          o.metres_per_unit = metres_per_unit;
          o.skip_first_frame = skip_first_frame;
          o.text = text_arg(text, "text");
          py::gil_scoped_release unlocked;
          return import_cmu_pair(bvh1.value, bvh2.value, o);
        },
        py::arg("bvh1"), py::arg("bvh2"), py::arg("fps") = 30.0,
        py::arg("metres_per_unit") = 0.056444, py::arg("skip_first_frame") = true,
        py::arg("text") = "",
        "Two BVH files of people recorded together (CMU skeleton) -> an Interaction.");
  m.def("read_interhuman_clip", [](const FsPath& root, const std::string& id) { return read_interhuman_clip(root.value, id); },
        py::arg("root"), py::arg("id"), release(),
        "Reads one clip of an InterHuman-format folder.");
  m.def("write_interhuman_clip",
        [](const FsPath& root, const std::string& id, const Interaction& interaction,
           const std::vector<std::string>& captions) { write_interhuman_clip(root.value, id, interaction, captions); },
        py::arg("root"), py::arg("id"),
        py::arg("interaction"), py::arg("captions"), release(),
        "Writes one clip in the InterHuman layout.");
}

void bind_bvh(py::module_& m) {
  py::class_<BvhData>(m, "Bvh", "A parsed BVH file (any hierarchy, any channel order).")
      .def_property_readonly("joint_names", [](const BvhData& b) {
        std::vector<std::string> names;
        for (const auto& j : b.joints) names.push_back(j.name);
        return names;
      })
      .def_property_readonly("joint_parents", [](const BvhData& b) {
        std::vector<int> parents;
        for (const auto& j : b.joints) parents.push_back(j.parent);
        return parents;
      })
      .def_readonly("n_frames", &BvhData::n_frames)
      .def_readonly("n_channels", &BvhData::n_channels)
      .def_readonly("frame_time", &BvhData::frame_time)
      .def("global_positions",
           [](const BvhData& b) { return tensor_to_numpy(b.global_positions()); },
           "Joint positions [n_frames, n_joints, 3] in file units.");
  m.def("read_bvh", [](const FsPath& path) { return read_bvh(path.value); }, py::arg("path"), release(),
        "Parses a BVH file.");
  m.attr("joint_names") = std::vector<std::string>(joint_names.begin(), joint_names.end());
  m.attr("joint_parents") = std::vector<int>(joint_parents.begin(), joint_parents.end());
}

}  // namespace

void bind_motion(py::module_& m) {
  bind_interaction(m);
  bind_bvh(m);
}

}  // namespace hitmm::py_bind
