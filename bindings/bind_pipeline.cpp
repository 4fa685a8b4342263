// Python bindings of the Pipeline: load a model folder, generate, edit (the GIL released while
// the model runs; the progress callback takes it back for each report).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/sequence.h"

namespace hitmm::py_bind {

namespace {

SamplingOptions sampling(int64_t iterations, double cfg_tmt, double cfg_trt, double temperature, int64_t top_k,
                         double choice_noise) {
  SamplingOptions s;
  s.iterations = iterations;
  s.cfg_tmt = cfg_tmt;
  s.cfg_trt = cfg_trt;
  s.temperature = temperature;
  s.top_k = top_k;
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
      .def(py::init([](const std::string& dir) {
             py::gil_scoped_release unlocked;
             return Pipeline::load(dir);
           }),
           py::arg("model_dir") = "")
      .def(
          "generate",
          [](const Pipeline& p, const std::string& text, int64_t frames, double seconds, uint64_t seed,
             int64_t variations, int64_t iterations, double cfg_tmt, double cfg_trt, double temperature,
             int64_t top_k, double choice_noise, const py::object& progress, bool wordnet, bool refine) {
            GenerateOptions o;
            o.refine = refine;
            o.text = text;
            o.wordnet = wordnet;
            o.frames = frames;
            o.seconds = seconds;
            o.seed = seed;
            o.variations = variations;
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
          [](const Pipeline& p, const Interaction& source, const std::string& text, int64_t start, int64_t end,
             const std::string& persons, uint64_t seed, int64_t iterations, double cfg_tmt, double cfg_trt,
             double temperature, int64_t top_k, double choice_noise, const py::object& progress, bool wordnet, bool refine) {
            EditOptions o;
            o.refine = refine;
            o.text = text;
            o.wordnet = wordnet;
            o.start = start;
            o.end = end;
            o.persons = parse_edit_persons(persons);
            o.seed = seed;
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
          py::arg("refine") = true, "-> ([Interaction], [warning], reading); refine: contact refinement inside the region")
      .def(
          "generate_sequence",
          [](const Pipeline& p, const py::list& segments, uint64_t seed, int64_t iterations, double cfg_tmt,
             double cfg_trt, double temperature, int64_t top_k, double choice_noise, const py::object& progress,
             bool wordnet, bool refine) {
            SequenceOptions o;
            for (const auto& item : segments) {
              const auto t = item.cast<py::tuple>();  // (text, seconds, persons)
              SequenceSegment s;
              s.text = t[0].cast<std::string>();
              s.seconds = t[1].cast<double>();
              s.persons = parse_edit_persons(t[2].cast<std::string>());
              o.segments.push_back(s);
            }
            o.seed = seed;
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
          [](const Pipeline& p, const std::string& text, bool wordnet) {
            std::vector<std::string> warnings;
            PromptReading r;
            {
              py::gil_scoped_release unlocked;
              r = p.read(text, wordnet, warnings);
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
