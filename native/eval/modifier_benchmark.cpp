#include "hitmm/eval/modifier_benchmark.h"

#include <sstream>

#include <nlohmann/json.hpp>

#include "hitmm/core/errors.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm {

void ModifierBenchmarkOptions::validate() const {
  if (data.empty()) throw InvalidArgument("data: a data folder with kinds.tsv is required");
  if (max_clips == 0 || max_clips < -1) {
    throw InvalidArgument("max_clips = " + std::to_string(max_clips) + " must be >= 1, or -1 for all");
  }
  if (seeds.empty()) throw InvalidArgument("seeds: at least one seed is required");
}

ModifierBenchmark benchmark_modifiers(const ModifierBenchmarkOptions& o,
                                      const std::function<void(int64_t, int64_t)>& progress) {
  o.validate();
  std::vector<std::string> ids = read_split(o.data, o.split);
  if (o.max_clips > 0 && static_cast<int64_t>(ids.size()) > o.max_clips) ids.resize(static_cast<size_t>(o.max_clips));
  if (ids.empty()) throw InvalidArgument("data: split '" + o.split + "' of " + o.data + " has no clips");
  ModifierBenchmark out;
  out.captions = captions_folder(o.split);
  const std::vector<ModifierClip> clips = load_modifier_clips(o.data, out.captions, ids);
  out.clips = static_cast<int64_t>(clips.size());
  out.data = measure_modifiers(clips);

  const auto pipeline = Pipeline::load(o.model_dir.empty() ? default_model_dir() : o.model_dir);
  std::vector<ModifierClip> made;
  const int64_t total = out.clips * static_cast<int64_t>(o.seeds.size());
  for (const ModifierClip& clip : clips) {
    for (uint64_t seed : o.seeds) {
      GenerateOptions go;
      go.text = clip.caption;  // the length is the model's estimate for the caption
      go.seed = seed;
      go.sampling = o.sampling;
      go.refine = o.refine;
      go.wordnet = o.wordnet;
      ModifierClip m = clip;
      m.joints = pipeline.generate(go).interactions.front().joints;  // [2, T, 22, 3]
      made.push_back(std::move(m));
      if (progress) progress(static_cast<int64_t>(made.size()), total);
    }
  }
  out.generations = static_cast<int64_t>(made.size());
  out.generated = measure_modifiers(made);
  return out;
}

std::string format_modifier_benchmark(const ModifierBenchmark& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "| modifier | measure | data: clips a / b · score | hitmm: generations a / b · score | rule | hitmm |\n";
  o << "|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.generated.size() && i < r.data.size(); ++i) {
    const ModifierCheck &d = r.data[i], &g = r.generated[i];
    o << "| " << g.modifier << " | " << g.measure << " | " << d.n_a << " / " << d.n_b << " · " << d.score << " | "
      << g.n_a << " / " << g.n_b << " · " << g.score << " | " << g.rule << " | " << (g.pass ? "obeyed" : "NOT obeyed")
      << " |\n";
  }
  return o.str();
}

std::string modifier_benchmark_json(const ModifierBenchmark& r) {
  auto checks = [](const std::vector<ModifierCheck>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& c : v) {
      a.push_back({{"modifier", c.modifier},
                   {"measure", c.measure},
                   {"n_a", c.n_a},
                   {"n_b", c.n_b},
                   {"mean_a", c.value_a},
                   {"mean_b", c.value_b},
                   {"score", c.score},
                   {"rule", c.rule},
                   {"pass", c.pass}});
    }
    return a;
  };
  const nlohmann::json j{{"clips", r.clips},
                         {"generations", r.generations},
                         {"captions", r.captions},
                         {"data", checks(r.data)},
                         {"generated", checks(r.generated)}};
  return j.dump(2);
}

}  // namespace hitmm
