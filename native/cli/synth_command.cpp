// hitmm synth: writes a procedurally generated, captioned two-person dataset in InterHuman's layout.
#include <iostream>
#include <sstream>

#include "commands.h"
#include "hitmm/data/synth.h"

namespace hitmm::cli {

namespace {

struct SynthArgs {
  std::string out;
  int64_t clips = 1000;
  uint64_t seed = 0;
  std::string kinds;
  int threads = 2;
};

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void run_synth(const SynthArgs& args) {
  SynthOptions options;
  options.clips = args.clips;
  options.seed = args.seed;
  options.kinds = split_commas(args.kinds);
  options.threads = args.threads;
  const SynthSummary s = write_synth_dataset(args.out, options);
  std::cout << "wrote " << s.clips << " clips (" << s.frames << " frames, " << s.frames / 30.0 / 60.0
            << " min of motion) to " << args.out << "\n"
            << "time " << s.seconds << " s, " << s.clips / std::max(1e-9, s.seconds) << " clips/s on "
            << options.threads << " threads\n";
}

}  // namespace

void add_synth_command(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  auto* cmd = app.add_subcommand("synth", "generate captioned two-person interactions (InterHuman layout)");
  cmd->add_option("-o,--out", args->out, "output directory")->required();
  cmd->add_option("-n,--clips", args->clips, "number of clips")->check(CLI::Range(int64_t{1}, int64_t{1000000}));
  cmd->add_option("-s,--seed", args->seed, "random seed (the same seed gives identical files)");
  cmd->add_option("--kinds", args->kinds, "comma-separated kinds (default: all)");
  cmd->add_option("--workers", args->threads, "generator threads")->check(CLI::Range(1, 64));
  cmd->callback([args] { run_guarded("synth", [&] { run_synth(*args); }); });
}

}  // namespace hitmm::cli
