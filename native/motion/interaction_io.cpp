#include "hitmm/motion/interaction_io.h"

#include <cmath>
#include <cstdint>
#include <functional>

#include <ATen/ATen.h>
#include <nlohmann/json.hpp>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

using nlohmann::json;

// Values rounded to 1e-6 (a micrometre) keep the files short; the reader takes any precision.
double rounded(float v) { return std::round(static_cast<double>(v) * 1e6) / 1e6; }

// tensor [T, ...inner] -> nested arrays.
json nested(const at::Tensor& t) {
  auto c = t.contiguous();
  const float* data = c.data_ptr<float>();
  const int64_t T = c.size(0), inner = c.numel() / std::max<int64_t>(T, 1);
  const int64_t last = c.size(-1), rows = inner / last;
  json frames = json::array();
  for (int64_t f = 0; f < T; ++f) {
    json frame = json::array();
    for (int64_t r = 0; r < rows; ++r) {
      json row = json::array();
      for (int64_t k = 0; k < last; ++k) row.push_back(rounded(data[(f * rows + r) * last + k]));
      frame.push_back(std::move(row));
    }
    if (c.dim() == 2) {
      frames.push_back(std::move(frame[0]));
    } else {
      frames.push_back(std::move(frame));
    }
  }
  return frames;
}

// nested arrays -> float32 tensor with the given shape; FormatError naming the field otherwise.
at::Tensor flat(const json& value, const std::vector<int64_t>& shape, const std::string& where) {
  std::vector<float> out;
  int64_t expected = 1;
  for (auto s : shape) expected *= s;
  out.reserve(static_cast<size_t>(expected));
  std::function<void(const json&, size_t)> walk = [&](const json& v, size_t depth) {
    if (depth == shape.size()) {
      if (!v.is_number()) throw FormatError(where + " holds a value that is not a number");
      double d = v.get<double>();
      if (!std::isfinite(d)) throw FormatError(where + " holds a non-finite number");
      out.push_back(static_cast<float>(d));
      return;
    }
    if (!v.is_array() || static_cast<int64_t>(v.size()) != shape[depth]) {
      throw FormatError(where + ": expected an array of " + std::to_string(shape[depth]) +
                        " at depth " + std::to_string(depth));
    }
    for (const auto& e : v) walk(e, depth + 1);
  };
  walk(value, 0);
  return at::tensor(out, at::kFloat).reshape(shape);
}

// An optional number field (FormatError naming it when it has another type).
double number_field(const json& j, const std::string& key, double fallback, const std::string& source) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw FormatError(source + ": \"" + key + "\" = " + j[key].dump() + " must be a number");
  return j[key].get<double>();
}

// An optional string field ("" when absent).
std::string string_field(const json& j, const std::string& key, const std::string& source) {
  if (!j.contains(key)) return "";
  if (!j[key].is_string()) throw FormatError(source + ": \"" + key + "\" must be a string");
  return j[key].get<std::string>();
}

// "segments": [{"text", "first", "end", "persons"}], in order, inside [0, T).
std::vector<InteractionSegment> read_segments(const json& list, int64_t T, const std::string& source) {
  if (!list.is_array()) throw FormatError(source + ": \"segments\" must be an array");
  std::vector<InteractionSegment> out;
  int64_t previous_end = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = source + ": segments[" + std::to_string(i) + "]";
    const auto& s = list[i];
    if (!s.is_object() || !s.contains("text") || !s["text"].is_string() || !s.contains("first") ||
        !s["first"].is_number_integer() || !s.contains("end") || !s["end"].is_number_integer()) {
      throw FormatError(where + " must be {\"text\": string, \"first\": integer, \"end\": integer, \"persons\"}");
    }
    InteractionSegment seg;
    seg.text = s["text"].get<std::string>();
    seg.first = s["first"].get<int64_t>();
    seg.end = s["end"].get<int64_t>();
    if (s.contains("persons")) {
      if (!s["persons"].is_string()) throw FormatError(where + ".persons must be a string");
      seg.persons = s["persons"].get<std::string>();
    }
    if (seg.persons != "both" && seg.persons != "first" && seg.persons != "second") {
      throw FormatError(where + ".persons = \"" + seg.persons + "\": allowed are both, first, second");
    }
    if (seg.first < previous_end || seg.end <= seg.first || seg.end > T) {
      throw FormatError(where + ": frames [" + std::to_string(seg.first) + ", " + std::to_string(seg.end) +
                        ") must follow the previous segment and lie inside the " + std::to_string(T) + " frames");
    }
    previous_end = seg.end;
    out.push_back(std::move(seg));
  }
  return out;
}

}  // namespace

std::string interaction_to_json(const Interaction& in) {
  in.validate();  // texts are UTF-8, so dump() below cannot fail
  json j;
  j["format"] = "hitmm.interaction";
  j["version"] = 1;
  j["fps"] = in.fps;
  j["n_frames"] = in.n_frames();
  j["text"] = in.text;
  j["seed"] = in.seed;
  if (!in.reading.empty()) j["reading"] = in.reading;  // optional: older readers skip it
  if (!in.segments.empty()) {
    j["segments"] = json::array();
    for (const auto& s : in.segments) {
      j["segments"].push_back({{"text", s.text}, {"first", s.first}, {"end", s.end}, {"persons", s.persons}});
    }
  }
  j["units"] = "metres";
  j["up"] = "+Y";
  j["floor_y"] = 0.0;
  j["joint_names"] = std::vector<std::string>(joint_names.begin(), joint_names.end());
  j["joint_parents"] = std::vector<int>(joint_parents.begin(), joint_parents.end());
  j["persons"] = json::array();
  for (int p = 0; p < n_persons; ++p) {
    j["persons"].push_back({{"joints", nested(in.joints[p])},
                            {"rotations", nested(in.rotations[p])},
                            {"contacts", nested(in.contacts[p])}});
  }
  return j.dump();
}

Interaction interaction_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw FormatError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", json()) != "hitmm.interaction") {
    throw FormatError(source + ": not a hitmm interaction (\"format\" must be \"hitmm.interaction\")");
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"] != 1) {
    throw FormatError(source + ": \"version\" = " + (j.contains("version") ? j["version"].dump() : "missing") +
                      " is not supported (only the integer 1)");
  }
  try {
    const auto& persons = j.at("persons");
    if (!persons.is_array() || persons.size() != n_persons) {
      throw FormatError(source + ": \"persons\" must be an array of 2 persons");
    }
    if (!persons[0].is_object() || !persons[0].contains("joints")) {
      throw FormatError(source + ": persons[0] must be an object with \"joints\"");
    }
    const auto& first = persons[0].at("joints");
    if (!first.is_array() || first.size() < 2) {
      throw FormatError(source + ": persons[0].joints must hold at least 2 frames");
    }
    const int64_t T = static_cast<int64_t>(first.size());
    if (j.contains("n_frames") && (!j["n_frames"].is_number_integer() || j["n_frames"] != T)) {
      throw FormatError(source + ": \"n_frames\" = " + j["n_frames"].dump() + " disagrees with the " +
                        std::to_string(T) + " frames of persons[0].joints");
    }
    std::vector<at::Tensor> joints, rotations, contacts;
    bool complete = true;
    for (int p = 0; p < n_persons; ++p) {
      const std::string where = source + ": persons[" + std::to_string(p) + "]";
      if (!persons[p].is_object()) throw FormatError(where + " must be an object");
      joints.push_back(flat(persons[p].at("joints"), {T, n_joints, 3}, where + ".joints"));
      complete = complete && persons[p].contains("rotations") && persons[p].contains("contacts");
      if (complete) {
        rotations.push_back(flat(persons[p]["rotations"], {T, n_joints, 4}, where + ".rotations"));
        contacts.push_back(flat(persons[p]["contacts"], {T, 4}, where + ".contacts"));
      }
    }
    const double fps = number_field(j, "fps", 30.0, source);
    const std::string text = string_field(j, "text", source);
    int64_t seed = -1;
    if (j.contains("seed")) {
      if (!j["seed"].is_number_integer()) {
        throw FormatError(source + ": \"seed\" = " + j["seed"].dump() + " must be an integer (-1: not generated)");
      }
      seed = j["seed"].is_number_unsigned() && j["seed"].get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)
                 ? -2
                 : j["seed"].get<int64_t>();
      if (seed < -1) {
        throw FormatError(source + ": \"seed\" = " + j["seed"].dump() +
                          " is outside the allowed range: -1 (not generated) or [0, 2^63-1]");
      }
    }
    Interaction out = Interaction::from_joints(at::stack(joints), text, seed, fps);
    const auto reading = j.find("reading");
    if (reading != j.end()) {
      if (!reading->is_string()) throw FormatError(source + ": \"reading\" must be a string");
      out.reading = reading->get<std::string>();
    }
    const auto segments = j.find("segments");
    if (segments != j.end()) out.segments = read_segments(*segments, T, source);
    if (complete) {
      out.rotations = at::stack(rotations);
      out.contacts = at::stack(contacts);
    }
    out.validate();
    return out;
  } catch (const json::exception& e) {
    throw FormatError(source + ": malformed interaction (" + e.what() + ")");
  } catch (const InvalidArgument& e) {
    throw FormatError(source + ": " + e.what());
  }
}

void save_interaction_json(const Interaction& in, const std::string& path) {
  write_file_atomic(path, interaction_to_json(in));
}

Interaction load_interaction_json(const std::string& path) {
  return interaction_from_json(read_file(path, file_limits::interaction_json), path);
}

void save_interaction_bvh(const Interaction& in, int person, const std::string& path) {
  in.validate();
  auto offsets = in.offsets(person);
  auto positions = in.joints[person];
  // Rotations are recomputed for these offsets so that the BVH's kinematics reproduce the joints.
  auto rotations = rotations_from_positions(positions, offsets);
  write_bvh(path, offsets, rotations, positions.select(1, pelvis), in.fps);
}

}  // namespace hitmm
