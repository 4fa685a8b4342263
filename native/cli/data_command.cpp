// hitmm data stats: statistics and physical checks of an InterHuman-layout dataset.
#include <iostream>

#include "commands.h"
#include "hitmm/data/data_stats.h"

namespace hitmm::cli {

namespace {

struct StatsArgs {
  std::string dir;
  bool check = false;
  int threads = 2;
  StatsThresholds limits;
};

void run_stats(const StatsArgs& args) {
  const DataStats stats = compute_data_stats(args.dir, args.threads);
  const auto checks = check_data_stats(stats, args.limits);
  std::cout << format_data_stats(stats, checks);
  bool pass = true;
  for (const auto& c : checks) pass = pass && c.pass;
  std::cout << (pass ? "all checks PASS" : "some checks FAIL") << "\n";
  if (args.check && !pass) throw CLI::RuntimeError(3);
}

}  // namespace

void add_data_command(CLI::App& app) {
  auto* data = app.add_subcommand("data", "tools for InterHuman-layout datasets");
  data->require_subcommand(1);
  auto args = std::make_shared<StatsArgs>();
  auto* stats = data->add_subcommand("stats", "clips per kind, lengths, vocabulary and physical checks");
  stats->add_option("dir", args->dir, "dataset root")->required()->check(CLI::ExistingDirectory);
  stats->add_flag("--check", args->check, "exit with status 3 when a check fails");
  stats->add_option("--workers", args->threads, "reader threads")->check(CLI::Range(1, 64));
  stats->add_option("--max-slide-cm", args->limits.slide_cm, "foot sliding limit (cm/frame)");
  stats->add_option("--max-penetration-cm", args->limits.penetration_cm, "ground penetration limit (cm)");
  stats->add_option("--max-handshake-cm", args->limits.handshake_cm, "handshake hand distance limit (cm)");
  stats->callback([args] { run_guarded("data stats", [&] { run_stats(*args); }); });
}

}  // namespace hitmm::cli
