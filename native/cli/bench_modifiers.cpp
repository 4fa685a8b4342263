// hitmm bench modifiers: are the modifiers a caption asks for (slowly, big, shyly, left hand, twice,
// from far away) visible in what the model generates from it? Beside each check, the data's own.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/runtime.h"
#include "hitmm/eval/contact_benchmark.h"
#include "hitmm/eval/modifier_benchmark.h"

namespace hitmm::cli {

namespace {

struct ModifierBenchArgs {
  ModifierBenchmarkOptions options;
  std::string seeds = "0";
  std::string out = "bench/results";
};

void run_modifiers(ModifierBenchArgs& a) {
  a.options.seeds = parse_seed_list(a.seeds);
  const auto r = benchmark_modifiers(a.options, [](int64_t done, int64_t total) {
    if (done % 50 == 0 || done == total) std::fprintf(stderr, "generated %lld / %lld\n", static_cast<long long>(done),
                                                      static_cast<long long>(total));
  });
  std::cout << r.clips << " clips of " << a.options.data << " (split " << a.options.split << ", first caption of "
            << r.captions << "/), " << r.generations << " generations with the estimated length"
            << (a.options.refine ? "" : ", no refinement") << (a.options.wordnet ? "" : ", no WordNet") << "\n\n"
            << format_modifier_benchmark(r);
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "modifiers.json").string();
  const nlohmann::json doc = {{"benchmark", "modifiers"},
                              {"model", a.options.model_dir},
                              {"data", a.options.data},
                              {"split", a.options.split},
                              {"seeds", a.options.seeds},
                              {"refine", a.options.refine},
                              {"wordnet", a.options.wordnet},
                              {"machine", nlohmann::json::parse(machine_description_json())},
                              {"results", nlohmann::json::parse(modifier_benchmark_json(r))}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

}  // namespace

void add_bench_modifiers(CLI::App& bench) {
  auto m = std::make_shared<ModifierBenchArgs>();
  auto* cmd = bench.add_subcommand(
      "modifiers", "does the model obey slowly / quickly, big / small, shyly, left / right, twice, far / close");
  cmd->add_option("--model", m->options.model_dir, "the model folder (default: the bundled model)");
  cmd->add_option("--data", m->options.data, "a data folder with kinds.tsv (hitmm synth's output)")->required();
  cmd->add_option("--split", m->options.split, "train, val, test or test_phrasing (held-out captions)")
      ->capture_default_str();
  cmd->add_option("--max-clips", m->options.max_clips, "the split's first clips (-1: all)")->capture_default_str();
  cmd->add_option("--seeds", m->seeds, "seeds per clip, e.g. 0 or 0-2")->capture_default_str();
  cmd->add_flag("--no-refine{false}", m->options.refine, "generate without the contact refinement");
  cmd->add_flag("--no-wordnet{false}", m->options.wordnet, "read the captions word for word");
  add_sampling_options(*cmd, m->options.sampling);
  cmd->add_option("--out", m->out, "folder for modifiers.json")->capture_default_str();
  cmd->callback([m] { run_guarded("bench modifiers", [&] { run_modifiers(*m); }); });
}

}  // namespace hitmm::cli
