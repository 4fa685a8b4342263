#include "hitmm/eval/reading_benchmark.h"

#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hitmm/core/errors.h"
#include "hitmm/data/contact_specs.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm {

namespace {

namespace fs = std::filesystem;

// texts [N] -> unit sentence vectors [N, Dt], read as generation reads them.
torch::Tensor embed(const Pipeline& pipeline, const std::vector<std::string>& texts, bool wordnet) {
  constexpr size_t kBatch = 256;
  std::vector<std::string> warnings;
  std::vector<torch::Tensor> parts;
  for (size_t i = 0; i < texts.size(); i += kBatch) {
    std::vector<std::string> read;
    for (size_t k = i; k < std::min(texts.size(), i + kBatch); ++k) read.push_back(pipeline.read(texts[k], wordnet, warnings).text);
    parts.push_back(pipeline.model().text->encode(read));
  }
  return torch::nn::functional::normalize(torch::cat(parts), torch::nn::functional::NormalizeFuncOptions().dim(1));
}

// The nearest kind (index into the means [K, Dt]) of each vector [N, Dt].
std::vector<int64_t> nearest(const torch::Tensor& vectors, const torch::Tensor& means) {
  const auto best = vectors.matmul(means.t()).argmax(1).contiguous();
  return std::vector<int64_t>(best.data_ptr<int64_t>(), best.data_ptr<int64_t>() + best.numel());
}

}  // namespace

void ReadingBenchmarkOptions::validate() const {
  if (data.empty()) throw InvalidArgument("bench readings: --data is required (a folder with kinds.tsv)");
  if (!fs::exists(fs::path(data) / "kinds.tsv")) {
    throw InvalidArgument("bench readings: " + data + " has no kinds.tsv: the benchmark needs each clip's kind");
  }
}

ReadingBenchmark benchmark_readings(const ReadingBenchmarkOptions& o) {
  o.validate();
  torch::NoGradGuard no_grad;
  const Pipeline pipeline = Pipeline::load(o.model_dir);
  const DataKinds kinds = read_data_kinds(o.data);
  const fs::path root(o.data);

  const std::vector<std::string> train = read_split(o.data, "train");
  std::vector<std::string> names;  // kinds seen in training, sorted
  for (const auto& id : train) names.push_back(kinds.kind(id));
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  auto index_of = [&](const std::string& kind) {
    return static_cast<int64_t>(std::lower_bound(names.begin(), names.end(), kind) - names.begin());
  };

  std::vector<std::string> train_texts;
  std::vector<int64_t> train_kinds;
  for (const auto& id : train) {
    for (const auto& c : read_captions((root / "annots" / (id + ".txt")).string())) {
      train_texts.push_back(c);
      train_kinds.push_back(index_of(kinds.kind(id)));
    }
  }
  if (train_texts.empty()) throw InvalidArgument("bench readings: " + o.data + " has no training captions");
  const auto vectors = embed(pipeline, train_texts, true);
  auto means = torch::zeros({static_cast<int64_t>(names.size()), vectors.size(1)});
  means.index_add_(0, torch::tensor(train_kinds), vectors);
  means = torch::nn::functional::normalize(means, torch::nn::functional::NormalizeFuncOptions().dim(1));

  // The graded captions: each clip's in-template captions beside its held-out ones, pairwise.
  const bool held_out = o.split == "test_phrasing" && fs::exists(root / "annots_phrasing");
  std::vector<std::string> plain, phrased;
  std::vector<int64_t> truth;
  for (const auto& id : read_split(o.data, o.split)) {
    const std::string kind = kinds.kind(id);
    if (!std::binary_search(names.begin(), names.end(), kind)) continue;  // a kind training lacks
    const auto a = read_captions((root / "annots" / (id + ".txt")).string());
    const auto b = held_out ? read_captions((root / "annots_phrasing" / (id + ".txt")).string()) : a;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
      plain.push_back(a[k]);
      phrased.push_back(b[k]);
      truth.push_back(index_of(kind));
    }
  }
  if (truth.empty()) throw InvalidArgument("bench readings: the " + o.split + " split of " + o.data + " has no captions of a trained kind");
  const auto by_plain = nearest(embed(pipeline, plain, true), means);
  const auto by_read = held_out ? nearest(embed(pipeline, phrased, true), means) : by_plain;
  const auto by_word = held_out ? nearest(embed(pipeline, phrased, false), means) : by_plain;

  ReadingBenchmark r;
  r.kinds = static_cast<int64_t>(names.size());
  r.training_captions = static_cast<int64_t>(train_texts.size());
  r.captions = static_cast<int64_t>(truth.size());
  r.has_held_out = held_out;
  std::vector<std::array<int64_t, 4>> counts(names.size(), {0, 0, 0, 0});  // captions, plain, read, word
  std::vector<std::map<int64_t, int64_t>> mistaken(names.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    auto& c = counts[static_cast<size_t>(truth[i])];
    ++c[0];
    c[1] += by_plain[i] == truth[i];
    c[2] += by_read[i] == truth[i];
    c[3] += by_word[i] == truth[i];
    if (by_read[i] != truth[i]) ++mistaken[static_cast<size_t>(truth[i])][by_read[i]];
  }
  const double n = static_cast<double>(truth.size());
  for (size_t k = 0; k < names.size(); ++k) {
    const auto& c = counts[k];
    if (c[0] == 0) continue;
    ReadingKindRow row;
    row.kind = names[k];
    row.captions = c[0];
    row.in_template = static_cast<double>(c[1]) / static_cast<double>(c[0]);
    row.held_out = static_cast<double>(c[2]) / static_cast<double>(c[0]);
    row.held_out_verbatim = static_cast<double>(c[3]) / static_cast<double>(c[0]);
    const auto most = std::max_element(mistaken[k].begin(), mistaken[k].end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    if (most != mistaken[k].end()) row.held_out_mistaken_for = names[static_cast<size_t>(most->first)];
    r.in_template += static_cast<double>(c[1]) / n;
    r.held_out += static_cast<double>(c[2]) / n;
    r.held_out_verbatim += static_cast<double>(c[3]) / n;
    r.rows.push_back(row);
  }
  return r;
}

std::string format_reading_benchmark(const ReadingBenchmark& r) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2);
  o << "Captions nearest their own kind's mean sentence vector (" << r.kinds << " kinds, means of " << r.training_captions
    << " training captions):\n\n";
  if (r.has_held_out) {
    o << "| kind (captions) | in-template | held-out, WordNet | held-out, word for word | held-out mostly taken for |\n"
         "|---|---|---|---|---|\n";
  } else {
    o << "| kind (captions) | in-template |\n|---|---|\n";
  }
  auto line = [&](const std::string& name, int64_t captions, double a, double b, double c, const std::string& as) {
    o << "| " << name << " (" << captions << ") | " << a;
    if (r.has_held_out) o << " | " << b << " | " << c << " | " << (as.empty() ? "-" : as);
    o << " |\n";
  };
  for (const auto& row : r.rows) {
    line(row.kind, row.captions, row.in_template, row.held_out, row.held_out_verbatim, row.held_out_mistaken_for);
  }
  line("all", r.captions, r.in_template, r.held_out, r.held_out_verbatim, "");
  return o.str();
}

std::string reading_benchmark_json(const ReadingBenchmark& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    rows.push_back({{"kind", row.kind},
                    {"captions", row.captions},
                    {"in_template", row.in_template},
                    {"held_out", row.held_out},
                    {"held_out_verbatim", row.held_out_verbatim},
                    {"held_out_mistaken_for", row.held_out_mistaken_for}});
  }
  return nlohmann::json({{"kinds", r.kinds},
                         {"training_captions", r.training_captions},
                         {"captions", r.captions},
                         {"has_held_out", r.has_held_out},
                         {"in_template", r.in_template},
                         {"held_out", r.held_out},
                         {"held_out_verbatim", r.held_out_verbatim},
                         {"per_kind", rows}})
      .dump();
}

}  // namespace hitmm
