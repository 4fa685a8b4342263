// hitmm bench <benchmark>: prints figures and writes them as JSON under bench/results with the
// machine's description. A benchmark never fails on a slow machine.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hitmm/motion/atomic_file.h"
#include "hitmm/eval/generation_benchmark.h"
#include "hitmm/train/training_benchmark.h"

namespace hitmm::cli {

namespace {

struct TrainBenchArgs {
  std::vector<std::string> configs{"default", "paper"};
  int64_t batch = 64;
  int64_t window = 64;
  int64_t steps = 10;
  std::string out = "bench/results";
};

void run_train_tokenizer(const TrainBenchArgs& a) {
  nlohmann::json results = nlohmann::json::array();
  for (const auto& config : a.configs) {
    auto r = benchmark_tokenizer_training(config, a.batch, a.window, a.steps);
    std::cout << "tokenizer training, config " << r.config << ": " << r.items_per_second
              << " windows/s (batch " << r.batch_size << " x " << r.window << " frames, "
              << r.steps << " steps, " << r.threads << " threads)\n";
    results.push_back({{"config", r.config}, {"batch", r.batch_size}, {"window", r.window},
                       {"steps", r.steps}, {"threads", r.threads}, {"seconds", r.seconds},
                       {"windows_per_second", r.items_per_second}});
  }
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "train_tokenizer.json").string();
  nlohmann::json doc = {{"benchmark", "train-tokenizer"},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"results", results}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

struct GenerateBenchArgs {
  std::vector<std::string> configs{"default", "paper"};
  std::string model;
  GenerationBenchmarkOptions options;
  std::string out = "bench/results";
};

void run_generate(const GenerateBenchArgs& a) {
  nlohmann::json results = nlohmann::json::array();
  std::vector<GenerationBenchmarkOptions> runs;
  if (!a.model.empty()) {
    runs.push_back(a.options);
    runs.back().model_dir = a.model;
  }
  for (const auto& c : a.configs) {
    runs.push_back(a.options);
    runs.back().config = c;
  }
  for (const auto& o : runs) {
    auto r = benchmark_generation(o);
    std::cout << r.label << ": AITS " << r.aits_seconds << " s for " << r.frames << " frames (";
    for (const auto& [s, v] : r.stage_seconds) std::cout << s << " " << v << " s; ";
    std::cout << "cold start " << r.cold_start_seconds << " s, peak " << r.peak_rss_mb << " MB); TMT "
              << r.tmt_gflops << " GFLOP/s (estimated) vs matmul " << r.matmul_gflops << " GFLOP/s;";
    for (const auto& [v, rate] : r.interactions_per_second) std::cout << " " << v << " variations: " << rate << "/s";
    std::cout << "\n";
    results.push_back(nlohmann::json::parse(r.to_json()));
  }
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "generate.json").string();
  nlohmann::json doc = {{"benchmark", "generate"},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"results", results}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "benchmarks that print figures and write bench/results");
  bench->require_subcommand(1);
  auto a = std::make_shared<TrainBenchArgs>();
  auto* train = bench->add_subcommand("train-tokenizer", "tokenizer training throughput (windows/s)");
  train->add_option("--config", a->configs, "configs to time")->capture_default_str();
  train->add_option("--batch", a->batch, "windows per step")->capture_default_str();
  train->add_option("--window", a->window, "frames per window")->capture_default_str();
  train->add_option("--steps", a->steps, "timed steps (after 2 warm-up steps)")->capture_default_str();
  train->add_option("--out", a->out, "folder for the JSON result")->capture_default_str();
  train->callback([a] { run_guarded("bench train-tokenizer", [&] { run_train_tokenizer(*a); }); });

  auto g = std::make_shared<GenerateBenchArgs>();
  auto* gen = bench->add_subcommand("generate", "inference time per sentence (AITS), by stage, and throughput");
  gen->add_option("--model", g->model, "also time this trained model folder");
  gen->add_option("--config", g->configs, "configs timed with random weights")->capture_default_str();
  gen->add_option("--frames", g->options.frames, "frames per interaction")->capture_default_str();
  gen->add_option("--repeats", g->options.repeats, "timed sentences")->capture_default_str();
  gen->add_option("--out", g->out, "folder for the JSON result")->capture_default_str();
  gen->callback([g] { run_guarded("bench generate", [&] { run_generate(*g); }); });
}

}  // namespace hitmm::cli
