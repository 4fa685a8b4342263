#include "hitmm/eval/contact_benchmark.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hitmm/data/contact_specs.h"
#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm {

namespace {

constexpr size_t best_captions = 10;

std::set<std::string> words_of(const std::string& text) {
  std::set<std::string> out;
  std::string word;
  for (char ch : text + " ") {
    if (std::isalpha(static_cast<unsigned char>(ch))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    } else if (!word.empty()) {
      out.insert(word);
      word.clear();
    }
  }
  return out;
}

double jaccard(const std::set<std::string>& a, const std::set<std::string>& b) {
  size_t shared = 0;
  for (const auto& w : a) shared += b.count(w);
  const size_t all = a.size() + b.size() - shared;
  return all ? static_cast<double>(shared) / static_cast<double>(all) : 0.0;
}

uint64_t parse_seed(const std::string& cell, const std::string& text) {
  size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (cell.empty() || used != cell.size() || cell[0] == '-') {
    throw InvalidArgument("seeds '" + text + "' are not allowed: write them as 0-9 or 0,3,5-7");
  }
  return v;
}

ContactBenchmarkRow run_prompt(const Pipeline& pipeline, const ContactBenchmarkOptions& o, const std::string& text,
                               const std::string& kind, const KindContactSpec* spec) {
  ContactBenchmarkRow row;
  row.text = text;
  row.kind = kind;
  row.contact_kind = spec != nullptr;
  if (spec) {
    row.spec = describe_contact_spec(*spec);
    row.data_pelvis_median_m = spec->pelvis_distance_m;
  }
  std::vector<double> best, pelvis, frames;
  double happened = 0;
  for (uint64_t seed : o.seeds) {
    GenerateOptions go;
    go.text = text;
    go.seconds = o.seconds;
    go.seed = seed;
    go.sampling = o.sampling;
    go.refine = o.refine;
    go.wordnet = o.wordnet;
    const auto made = pipeline.generate(go).interactions.front();
    const auto distance = pelvis_distances(made.joints).contiguous();  // [T]
    pelvis.push_back(quantile(std::vector<double>(distance.data_ptr<double>(),
                                                  distance.data_ptr<double>() + distance.numel()),
                              0.5));
    frames.push_back(static_cast<double>(made.n_frames()));
    if (!spec) continue;
    const auto contact = measure_contact(made.joints, *spec);
    happened += contact.happened ? 1 : 0;
    best.push_back(100 * contact.best_m);
  }
  row.generations = static_cast<int64_t>(o.seeds.size());
  if (!best.empty()) row.contact_rate = happened / static_cast<double>(best.size());
  row.best_median_cm = quantile(best, 0.5);
  row.best_p90_cm = quantile(best, 0.9);
  row.pelvis_median_m = quantile(pelvis, 0.5);
  row.frames_median = quantile(frames, 0.5);
  return row;
}

}  // namespace

void ContactBenchmarkOptions::validate() const {
  if (data.empty()) throw InvalidArgument("data: at least one data folder (with kinds.tsv, contacts.tsv) is required");
  if (texts.empty()) throw InvalidArgument("texts: at least one prompt is required");
  if (!kinds.empty() && kinds.size() != texts.size()) {
    throw InvalidArgument("kinds: " + std::to_string(kinds.size()) + " given for " + std::to_string(texts.size()) +
                          " texts; give none or one per text");
  }
  if (seeds.empty()) throw InvalidArgument("seeds: at least one seed is required");
  if (seconds < 0) throw InvalidArgument("seconds = " + std::to_string(seconds) + " must be >= 0 (0: estimated)");
}

std::vector<uint64_t> parse_seed_list(const std::string& text) {
  std::vector<uint64_t> out;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    const auto dash = part.find('-', 1);
    if (dash == std::string::npos) {
      out.push_back(parse_seed(part, text));
      continue;
    }
    const uint64_t lo = parse_seed(part.substr(0, dash), text), hi = parse_seed(part.substr(dash + 1), text);
    if (hi < lo || hi - lo >= 10000) {
      throw InvalidArgument("seeds '" + text +
                            "' are not allowed: write them as 0-9 or 0,3,5-7 (lo <= hi, at most 10000 seeds)");
    }
    for (uint64_t s = lo; s <= hi; ++s) out.push_back(s);
  }
  if (out.empty()) throw InvalidArgument("seeds '" + text + "' are not allowed: write them as 0-9 or 0,3,5-7");
  return out;
}

std::string kind_for_text(const std::string& text, const std::vector<std::string>& roots, double* score) {
  const auto prompt = words_of(text);
  std::map<std::string, std::vector<double>> scores;
  for (const auto& root : roots) {
    const DataKinds kinds = read_data_kinds(root);
    for (const auto& [id, kind] : kinds.kind_of) {
      const auto path = (std::filesystem::path(root) / "annots" / (id + ".txt")).string();
      if (!std::filesystem::exists(path)) continue;
      for (const auto& caption : read_captions(path)) scores[kind].push_back(jaccard(prompt, words_of(caption)));
    }
  }
  if (scores.empty()) throw InvalidArgument("data: no captioned clips listed in kinds.tsv to match '" + text + "'");
  std::string best;
  double best_score = -1;
  for (auto& [kind, s] : scores) {
    const size_t n = std::min(best_captions, s.size());
    std::partial_sort(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n), s.end(), std::greater<double>());
    double mean = 0;
    for (size_t i = 0; i < n; ++i) mean += s[i] / static_cast<double>(n);
    if (mean > best_score) {
      best_score = mean;
      best = kind;
    }
  }
  if (score) *score = best_score;
  return best;
}

std::vector<ContactBenchmarkRow> benchmark_contacts(const ContactBenchmarkOptions& o) {
  o.validate();
  const auto specs = derive_contact_specs(o.data);
  const auto pipeline = Pipeline::load(o.model_dir.empty() ? default_model_dir() : o.model_dir);
  std::vector<ContactBenchmarkRow> rows;
  for (size_t i = 0; i < o.texts.size(); ++i) {
    double score = 1.0;
    const std::string kind = o.kinds.empty() ? kind_for_text(o.texts[i], o.data, &score) : o.kinds[i];
    const auto spec = specs.find(kind);
    rows.push_back(run_prompt(pipeline, o, o.texts[i], kind, spec == specs.end() ? nullptr : &spec->second));
    rows.back().kind_score = score;
  }
  return rows;
}

std::string format_contact_benchmark(const std::vector<ContactBenchmarkRow>& rows) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  for (const auto& r : rows) {
    o.precision(2);
    o << "\"" << r.text << "\" -> kind " << r.kind << " (caption match " << r.kind_score << "), " << r.generations
      << " seeds, median " << static_cast<int64_t>(r.frames_median) << " frames\n";
    if (r.contact_kind) {
      o << "  contact rate " << r.contact_rate;
      o.precision(1);
      o << ", best-frame distance median " << r.best_median_cm << " cm, p90 " << r.best_p90_cm << " cm\n";
      o << "  spec: " << r.spec << "\n";
    } else {
      o << "  the data has no contacts for kind " << r.kind << "\n";
    }
    o.precision(2);
    o << "  pelvis distance median " << r.pelvis_median_m << " m";
    if (r.contact_kind) o << " (data " << r.data_pelvis_median_m << " m)";
    o << "\n";
  }
  return o.str();
}

std::string contact_benchmark_json(const std::vector<ContactBenchmarkRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json j{{"text", r.text},
                     {"kind", r.kind},
                     {"kind_score", r.kind_score},
                     {"generations", r.generations},
                     {"frames_median", r.frames_median},
                     {"pelvis_distance_median_m", r.pelvis_median_m}};
    if (r.contact_kind) {
      j["spec"] = r.spec;
      j["contact_rate"] = r.contact_rate;
      j["best_distance_median_cm"] = r.best_median_cm;
      j["best_distance_p90_cm"] = r.best_p90_cm;
      j["data_pelvis_distance_median_m"] = r.data_pelvis_median_m;
    }
    out.push_back(j);
  }
  return out.dump(2);
}

}  // namespace hitmm
