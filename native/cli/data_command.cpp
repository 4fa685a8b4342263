// hitmm data stats: statistics and physical checks of an InterHuman-layout dataset.
#include <iostream>

#include "commands.h"
#include "hitmm/data/data_stats.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/modifier_bench.h"
#include "hitmm/core/atomic_file.h"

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

struct ModifierArgs {
  std::string dir;
  std::string split;
  std::string captions;
  std::string out;
  bool check = false;
};

void run_modifiers(const ModifierArgs& args) {
  const std::vector<std::string> ids = args.split.empty() ? std::vector<std::string>{} : read_split(args.dir, args.split);
  const std::string captions = !args.captions.empty() ? args.captions : captions_folder(args.split);
  const auto clips = load_modifier_clips(args.dir, captions, ids);
  const auto checks = measure_modifiers(clips);
  std::string report = "clips " + std::to_string(clips.size()) + " of " + args.dir +
                       (args.split.empty() ? "" : " (split " + args.split + ")") + ", captions from " + captions +
                       "/ (first caption)\n\n" + format_modifier_checks(checks);
  std::cout << report;
  if (!args.out.empty()) write_file_atomic(args.out, report);
  bool pass = true;
  for (const auto& c : checks) pass = pass && c.pass;
  std::cout << (pass ? "all modifiers obeyed" : "some modifiers not obeyed") << "\n";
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

  auto margs = std::make_shared<ModifierArgs>();
  auto* mods = data->add_subcommand("modifiers", "is each modifier a caption asks for (slowly, big, shyly, left hand, "
                                                  "twice, from far away) visible in the motion?");
  mods->add_option("dir", margs->dir, "InterHuman-format folder with kinds.tsv (a synth dataset, or generated clips)")
      ->required()
      ->check(CLI::ExistingDirectory);
  mods->add_option("--split", margs->split, "only this split's clips (train, val, test, test_phrasing); default all");
  mods->add_option("--captions", margs->captions, "caption folder (default: annots, annots_phrasing for test_phrasing)");
  mods->add_option("--out", margs->out, "also write the table to this file");
  mods->add_flag("--check", margs->check, "exit with status 3 when a modifier is not obeyed");
  mods->callback([margs] { run_guarded("data modifiers", [&] { run_modifiers(*margs); }); });
}

}  // namespace hitmm::cli
