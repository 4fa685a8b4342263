// Python bindings of the Pipeline: load a model folder, generate, edit (the GIL released while
// the model runs; the progress callback takes it back for each report).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <limits>

#include "bindings.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/sequence.h"

namespace hitmm::py_bind {

namespace {

constexpr int64_t int64_max = std::numeric_limits<int64_t>::max();
constexpr int64_t int64_min = std::numeric_limits<int64_t>::min();

SamplingOptions sampling(const py::object& iterations, double cfg_tmt, double cfg_trt, double temperature,
                         const py::object& top_k, double choice_noise) {
  SamplingOptions s;
  s.iterations = int_arg(iterations, "iterations", 1, 100);
  s.cfg_tmt = cfg_tmt;
  s.cfg_trt = cfg_trt;
  s.temperature = temperature;
  s.top_k = int_arg(top_k, "top_k", 0, 1000000000);
  s.choice_noise = choice_noise;
  return s;
}

// A Python callable (fraction, stage) -> bool | None, called with the GIL held.
ProgressCallback progress_of(const py::object& callback) {
  if (callback.is_none()) return {};
  auto shared = std::make_shared<py::object>(callback);
  return [shared](double fraction, const std::string& stage) {
    py::gil_scoped_acquire gil;
    py::object answer = (*shared)(fraction, stage);
    return answer.is_none() || answer.cast<bool>();
  };
}

py::dict reading_dict(const PromptReading& r) {
  py::list mappings;
  for (const auto& m : r.mappings) mappings.append(py::make_tuple(m.word, m.as));
  py::dict out;
  out["text"] = r.text;
  out["mappings"] = mappings;
  out["unknown"] = r.unknown;
  out["description"] = r.describe();
  return out;
}

py::tuple result_tuple(GenerateResult&& r) {
  return py::make_tuple(std::move(r.interactions), std::move(r.warnings), reading_dict(r.reading));
}

}  // namespace

void bind_pipeline(py::module_& m) {
  py::class_<Pipeline>(m, "Pipeline", "A loaded model (use hitmm.load).")
      .def(py::init([](const py::object& dir) {
             const std::string path = dir.is_none() ? std::string() : path_arg(dir);
             py::gil_scoped_release unlocked;
             return Pipeline::load(path);
           }),
           py::arg("model_dir") = py::none())
      .def(
          "generate",
          [](const Pipeline& p, const py::object& text, const py::object& frames, double seconds,
             const py::object& seed, const py::object& variations, const py::object& iterations, double cfg_tmt,
             double cfg_trt, double temperature, const py::object& top_k, double choice_noise,
             const py::object& progress, bool wordnet, bool refine) {
            GenerateOptions o;
            o.refine = refine;
            o.text = text_arg(text, "text");
            o.wordnet = wordnet;
            o.frames = int_arg(frames, "frames", 0, int64_max);
            o.seconds = seconds;
            o.seed = seed_arg(seed);
            o.variations = int_arg(variations, "variations", 1, max_variations);
            o.sampling = sampling(iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise);
            auto callback = progress_of(progress);
            GenerateResult r;
            {
              py::gil_scoped_release unlocked;
              r = p.generate(o, callback);
            }
            return result_tuple(std::move(r));
          },
          py::arg("text"), py::arg("frames"), py::arg("seconds"), py::arg("seed"), py::arg("variations"),
          py::arg("iterations"), py::arg("cfg_tmt"), py::arg("cfg_trt"), py::arg("temperature"),
          py::arg("top_k"), py::arg("choice_noise"), py::arg("progress"), py::arg("wordnet") = true, py::arg("refine") = true,
          "-> ([Interaction], [warning], reading {text, mappings [(word, as)], unknown, description}); refine: contact refinement after decoding")
      .def(
          "edit",
          [](const Pipeline& p, const Interaction& source, const py::object& text, const py::object& start,
             const py::object& end, const std::string& persons, const py::object& seed, const py::object& iterations,
             double cfg_tmt, double cfg_trt, double temperature, const py::object& top_k, double choice_noise,
             const py::object& progress, bool wordnet, bool refine, bool approach) {
            EditOptions o;
            o.refine = refine;
            o.approach = approach;
            o.text = text_arg(text, "text");
            o.wordnet = wordnet;
            o.start = int_arg(start, "start", int64_min, int64_max);
            o.end = int_arg(end, "end", int64_min, int64_max);
            o.persons = parse_edit_persons(persons);
            o.seed = seed_arg(seed);
            o.sampling = sampling(iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise);
            auto callback = progress_of(progress);
            GenerateResult r;
            {
              py::gil_scoped_release unlocked;
              r = p.edit(source, o, callback);
            }
            return result_tuple(std::move(r));
          },
          py::arg("interaction"), py::arg("text"), py::arg("start"), py::arg("end"), py::arg("persons"),
          py::arg("seed"), py::arg("iterations"), py::arg("cfg_tmt"), py::arg("cfg_trt"), py::arg("temperature"),
          py::arg("top_k"), py::arg("choice_noise"), py::arg("progress"), py::arg("wordnet") = true,
          py::arg("refine") = true, py::arg("approach") = true,
          "-> ([Interaction], [warning], reading); refine: contact refinement inside the region; approach: walk up "
          "first where the text stands the persons closer than they stand")
      .def(
          "generate_sequence",
          [](const Pipeline& p, const py::list& segments, const py::object& seed, const py::object& iterations,
             double cfg_tmt, double cfg_trt, double temperature, const py::object& top_k, double choice_noise,
             const py::object& progress, bool wordnet, bool refine) {
            SequenceOptions o;
            for (const auto& item : segments) {
              const auto t = item.cast<py::tuple>();  // (text, seconds, persons)
              SequenceSegment s;
              s.text = text_arg(t[0], "segment text");
              s.seconds = t[1].cast<double>();
              s.persons = parse_edit_persons(t[2].cast<std::string>());
              o.segments.push_back(s);
            }
            o.seed = seed_arg(seed);
            o.wordnet = wordnet;
            o.refine = refine;
            o.sampling = sampling(iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise);
            auto callback = progress_of(progress);
            GenerateResult r;
            {
              py::gil_scoped_release unlocked;
              r = generate_sequence(p, o, callback);
            }
            return result_tuple(std::move(r));
          },
          py::arg("segments"), py::arg("seed"), py::arg("iterations"), py::arg("cfg_tmt"), py::arg("cfg_trt"),
          py::arg("temperature"), py::arg("top_k"), py::arg("choice_noise"), py::arg("progress"),
          py::arg("wordnet") = true, py::arg("refine") = true,
          "segments [(text, seconds (0: estimated), persons)] -> ([Interaction], [warning], reading)")
      .def(
          "read",
          [](const Pipeline& p, const py::object& text, bool wordnet) {
            const std::string utf8 = text_arg(text, "text");
            std::vector<std::string> warnings;
            PromptReading r;
            {
              py::gil_scoped_release unlocked;
              r = p.read(utf8, wordnet, warnings);
            }
            return py::make_tuple(reading_dict(r), warnings);
          },
          py::arg("text"), py::arg("wordnet") = true, "How the model reads a text -> (reading, [warning])")
      .def_property_readonly("fps", &Pipeline::fps)
      .def_property_readonly("min_frames", &Pipeline::min_frames)
      .def_property_readonly("max_frames", &Pipeline::max_frames)
      .def_property_readonly("model_dir", [](const Pipeline& p) { return p.model().dir; })
      .def_property_readonly("manifest", [](const Pipeline& p) { return p.model().manifest_json; });
  m.def("default_model_dir", &default_model_dir,
        "$HITMM_MODEL_DIR, else the model bundled with the source tree.");
}

}  // namespace hitmm::py_bind
