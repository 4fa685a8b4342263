#include "hitmm/eval/generation_benchmark.h"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/core/errors.h"
#include "hitmm/core/runtime.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/random_model.h"

namespace hitmm {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

double matmul_gflops() {
  auto a = torch::randn({1024, 1024}), b = torch::randn({1024, 1024});
  torch::mm(a, b);
  const int reps = 10;
  const auto t = Clock::now();
  for (int i = 0; i < reps; ++i) torch::mm(a, b);
  return reps * 2.0 * 1024 * 1024 * 1024 / since(t) / 1e9;
}

// Multiply-adds x 2 of one TMT forward over B sequences of L interleaved tokens: per block the
// temporal attention (4 L D^2 projections + 2 L^2 D scores / mixing) and FFN (2 L D ff), the
// interactive self and cross attention (8 L D^2 + 2 L^2 D) and FFN; then the head (L D K).
double tmt_flops(const TmtConfig& c, int64_t B, int64_t L) {
  const double D = static_cast<double>(c.latent), F = static_cast<double>(c.ff), l = static_cast<double>(L);
  const double block = 12 * l * D * D + 4 * l * l * D + 4 * l * D * F;
  return 2.0 * static_cast<double>(B) * (static_cast<double>(c.layers) * block + l * D * static_cast<double>(c.n_codes));
}

// Runs one generate and adds each stage's duration (from the progress reports) to `stages`.
void timed_generate(const Pipeline& p, const GenerateOptions& o, std::map<std::string, double>& stages) {
  std::string stage;
  auto last = Clock::now();
  p.generate(o, [&](double, const std::string& s) {
    if (s != stage) {
      if (!stage.empty()) stages[stage] += since(last);
      stage = s;
      last = Clock::now();
    }
    return true;
  });
}

}  // namespace

GenerationBenchmarkResult benchmark_generation(const GenerationBenchmarkOptions& o) {
  if (o.repeats < 1 || o.frames < 1) throw InvalidArgument("bench generate needs repeats >= 1 and frames >= 1");
  init_runtime();
  GenerationBenchmarkResult r;
  r.frames = o.frames;
  r.repeats = o.repeats;
  std::string dir = o.model_dir;
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("hitmm_bench_random_" + o.config)).string();
    write_random_model(dir, named_random_model(o.config));
    r.label = "random " + o.config;
  } else {
    r.label = dir;
  }
  GenerateOptions g;
  g.text = "one person waves and the other waves back";
  g.frames = o.frames;
  auto t = Clock::now();
  Pipeline pipeline = Pipeline::load(dir);
  r.load_seconds = since(t);
  std::map<std::string, double> first;
  timed_generate(pipeline, g, first);
  r.cold_start_seconds = since(t);

  std::map<std::string, double> stages;
  t = Clock::now();
  for (int64_t i = 0; i < o.repeats; ++i) {
    g.seed = static_cast<uint64_t>(i + 1);
    timed_generate(pipeline, g, stages);
  }
  r.aits_seconds = since(t) / static_cast<double>(o.repeats);
  for (const char* s : {"text", "tmt", "trt", "decode", "joints", "refine"}) r.stage_seconds.emplace_back(s, stages[s] / o.repeats);

  const auto& tmt = pipeline.model().tmt->config();
  const int64_t n = (o.frames - 1 + 3) / 4;
  const double per_sentence = static_cast<double>(g.sampling.iterations) * tmt_flops(tmt, 2, 2 * n);
  if (stages["tmt"] > 0) r.tmt_gflops = per_sentence * static_cast<double>(o.repeats) / stages["tmt"] / 1e9;
  r.matmul_gflops = matmul_gflops();

  for (int64_t v : o.variations) {
    g.variations = v;
    t = Clock::now();
    pipeline.generate(g);
    r.interactions_per_second.emplace_back(v, static_cast<double>(v) / since(t));
  }
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

std::string GenerationBenchmarkResult::to_json() const {
  nlohmann::json stages = nlohmann::json::object(), rates = nlohmann::json::object();
  for (const auto& [s, v] : stage_seconds) stages[s] = v;
  for (const auto& [v, rate] : interactions_per_second) rates[std::to_string(v)] = rate;
  nlohmann::json j = {{"model", label}, {"frames", frames}, {"repeats", repeats},
                      {"load_seconds", load_seconds}, {"cold_start_seconds", cold_start_seconds},
                      {"aits_seconds", aits_seconds}, {"stage_seconds", stages},
                      {"peak_rss_mb", peak_rss_mb}, {"matmul_gflops", matmul_gflops},
                      {"tmt_gflops_estimated", tmt_gflops}, {"interactions_per_second_by_variations", rates}};
  return j.dump(2);
}

}  // namespace hitmm
