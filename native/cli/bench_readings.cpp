// hitmm bench readings: does the text encoder place each caption nearest its own kind, for the
// captions training used and for phrasings it never saw (reading_benchmark.h)?
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/runtime.h"
#include "hitmm/eval/reading_benchmark.h"

namespace hitmm::cli {

namespace {

struct ReadingBenchArgs {
  ReadingBenchmarkOptions options;
  std::string out = "bench/results";
};

void run_readings(const ReadingBenchArgs& a) {
  const auto r = benchmark_readings(a.options);
  std::cout << r.captions << " captions of " << a.options.data << " (split " << a.options.split << ")\n\n"
            << format_reading_benchmark(r);
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "readings.json").string();
  const nlohmann::json doc = {{"benchmark", "readings"},
                              {"model", a.options.model_dir},
                              {"data", a.options.data},
                              {"split", a.options.split},
                              {"machine", nlohmann::json::parse(machine_description_json())},
                              {"results", nlohmann::json::parse(reading_benchmark_json(r))}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

}  // namespace

void add_bench_readings(CLI::App& bench) {
  auto a = std::make_shared<ReadingBenchArgs>();
  auto* cmd = bench.add_subcommand(
      "readings", "does the text encoder place in-template and held-out captions nearest their own kind (text only)");
  cmd->add_option("--model", a->options.model_dir, "the model folder (default: the bundled model)");
  cmd->add_option("--data", a->options.data, "a data folder with kinds.tsv (hitmm synth's output)")->required();
  cmd->add_option("--split", a->options.split, "the clips graded: test_phrasing (with held-out captions), test, val, train")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "folder for readings.json")->capture_default_str();
  cmd->callback([a] { run_guarded("bench readings", [&] { run_readings(*a); }); });
}

}  // namespace hitmm::cli
