// hitmm bench <benchmark>: prints figures and writes them as JSON under bench/results with the
// machine's description. A benchmark never fails on a slow machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench_summary.h"
#include "commands.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/eval/contact_benchmark.h"
#include "hitmm/eval/generation_benchmark.h"
#include "hitmm/eval/reconstruction_contacts.h"
#include "hitmm/eval/sequence_benchmark.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/text/lexical_front_end.h"
#include "hitmm/train/training_benchmark.h"

namespace hitmm::cli {

namespace {

struct TrainBenchArgs {
  bool tmt = false;  // else the tokenizer
  std::vector<std::string> configs{"default", "paper"};
  int64_t batch = 64;
  int64_t window = 64;  // tokenizer: frames per window; TMT: tokens per person
  int64_t steps = 10;
  std::string out = "bench/results";
};

void run_train(const TrainBenchArgs& a) {
  nlohmann::json results = nlohmann::json::array();
  const char* unit = a.tmt ? "sequences" : "windows";
  for (const auto& config : a.configs) {
    auto r = a.tmt ? benchmark_tmt_training(config, a.batch, a.window, a.steps)
                   : benchmark_tokenizer_training(config, a.batch, a.window, a.steps);
    std::cout << (a.tmt ? "TMT" : "tokenizer") << " training, config " << r.config << ": " << r.items_per_second
              << " " << unit << "/s (batch " << r.batch_size << " x " << r.window << (a.tmt ? " tokens, " : " frames, ")
              << r.steps << " steps, " << r.threads << " threads)\n";
    results.push_back({{"config", r.config}, {"batch", r.batch_size}, {"window", r.window},
                       {"steps", r.steps}, {"threads", r.threads}, {"seconds", r.seconds},
                       {std::string(unit) + "_per_second", r.items_per_second}});
  }
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / (a.tmt ? "train_tmt.json" : "train_tokenizer.json")).string();
  nlohmann::json doc = {{"benchmark", a.tmt ? "train-tmt" : "train-tokenizer"},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"results", results}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << " and " << write_bench_summary(a.out) << "\n";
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
  std::cout << "wrote " << path << " and " << write_bench_summary(a.out) << "\n";
}

std::string num_ms(double ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f", ms);
  return buffer;
}

struct WordNetBenchArgs {
  std::string model;
  int64_t repeats = 20;
  std::string out = "bench/results";
};

// Phrasings users type that the training captions do not use (issue 22), and captions it does.
const std::vector<std::string>& wordnet_bench_prompts() {
  static const std::vector<std::string> prompts = {
      "They meet and clasp right hands.", "Two old friends embrace warmly.",
      "He gives the other person a hard shove.", "Two people stride toward each other and hug.",
      "One person salutes and the other salutes back.", "A man and a woman chat, then he waves goodbye.",
      "They waltz together slowly and she twirls.", "She comforts her sad friend with a gentle pat.",
      "The first person nudges the second, who stumbles.", "One person extends the right hand and the other shakes it."};
  return prompts;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void run_wordnet(const WordNetBenchArgs& a) {
  if (a.repeats < 1) throw InvalidArgument("--repeats = " + std::to_string(a.repeats) + " must be >= 1");
  const auto pipeline = Pipeline::load(a.model);
  const std::string dir = default_wordnet_dir();
  auto t0 = std::chrono::steady_clock::now();
  auto wordnet = std::make_shared<const WordNet>(WordNet::load(dir));
  const double load_ms = ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  const LexicalFrontEnd front_end(pipeline.model().text->vocabulary(), wordnet);
  const double index_ms = ms_since(t0);
  nlohmann::json prompts = nlohmann::json::array();
  double total_ms = 0.0, worst_ms = 0.0;
  for (const auto& text : wordnet_bench_prompts()) {
    PromptReading reading;
    t0 = std::chrono::steady_clock::now();
    for (int64_t r = 0; r < a.repeats; ++r) reading = front_end.read(text);
    const double ms = ms_since(t0) / static_cast<double>(a.repeats);
    total_ms += ms;
    worst_ms = std::max(worst_ms, ms);
    std::cout << num_ms(ms) << " ms  " << text << "\n          read as " << reading.describe() << "\n";
    prompts.push_back({{"text", text}, {"reading", reading.describe()}, {"ms", ms}});
  }
  const double mean_ms = total_ms / static_cast<double>(wordnet_bench_prompts().size());
  std::cout << "WordNet " << dir << ": load " << num_ms(load_ms) << " ms, vocabulary of "
            << pipeline.model().text->vocabulary().size() << " words lemmatised in " << num_ms(index_ms)
            << " ms; per prompt " << num_ms(mean_ms) << " ms mean, " << num_ms(worst_ms) << " ms worst (of "
            << a.repeats << " repeats each)\n";
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "wordnet.json").string();
  nlohmann::json doc = {{"benchmark", "wordnet"},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"model", pipeline.model().dir},
                        {"wordnet_dir", dir},
                        {"load_ms", load_ms},
                        {"vocabulary_index_ms", index_ms},
                        {"repeats", a.repeats},
                        {"mean_ms_per_prompt", mean_ms},
                        {"worst_ms_per_prompt", worst_ms},
                        {"prompts", prompts}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << " and " << write_bench_summary(a.out) << "\n";
}

struct ContactBenchArgs {
  ContactBenchmarkOptions options;
  std::vector<std::string> texts;
  std::string seeds = "0-9";
  std::string out = "bench/results";
};

void run_contacts(ContactBenchArgs& a) {
  if (!a.texts.empty()) a.options.texts = a.texts;
  a.options.seeds = parse_seed_list(a.seeds);
  const auto rows = benchmark_contacts(a.options);
  std::cout << format_contact_benchmark(rows);
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "contacts.json").string();
  nlohmann::json doc = {{"benchmark", "contacts"},
                        {"model", a.options.model_dir},
                        {"data", a.options.data},
                        {"seconds", a.options.seconds},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"results", nlohmann::json::parse(contact_benchmark_json(rows))}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

struct ReconstructionBenchArgs {
  ReconstructionContactOptions options;
  std::string out = "bench/results";
};

void run_reconstruction(const ReconstructionBenchArgs& a) {
  const auto r = reconstruction_contacts(a.options);
  std::printf("%s: %lld %s clips of %s through the tokenizer and back (%lld layers)\n", a.options.tokenizer.c_str(),
              static_cast<long long>(r.clips), a.options.split.c_str(), a.options.data.c_str(),
              static_cast<long long>(r.layers));
  std::printf("  MPJPE %.1f mm; wrists %.1f mm relative to the pelvis, %.1f mm in the shared frame; contact rate %.2f\n",
              r.mpjpe_mm, r.wrist_local_mm, r.wrist_world_mm, r.contact_rate);
  std::cout << format_accuracy(r.kinds);
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "reconstruction.json").string();
  nlohmann::json kinds = nlohmann::json::array();
  for (const auto& k : r.kinds) {
    kinds.push_back({{"kind", k.kind}, {"clips", k.clips}, {"contact_kind", k.contact_kind},
                     {"contact_rate", k.contact_rate}, {"best_median_cm", k.best_median_cm},
                     {"pelvis_error_cm", k.pelvis_error_cm}, {"facing_error_deg", k.facing_error_deg}});
  }
  nlohmann::json doc = {{"benchmark", "reconstruction"}, {"tokenizer", a.options.tokenizer},
                        {"data", a.options.data}, {"split", a.options.split}, {"clips", r.clips},
                        {"layers", r.layers}, {"mpjpe_mm", r.mpjpe_mm}, {"wrist_local_mm", r.wrist_local_mm},
                        {"wrist_world_mm", r.wrist_world_mm}, {"contact_rate", r.contact_rate}, {"kinds", kinds}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

struct SequenceBenchArgs {
  SequenceBenchmarkOptions options;
  std::string out = "bench/results";
};

void run_sequence(const SequenceBenchArgs& a) {
  const auto rows = benchmark_sequences(a.options);
  std::cout << format_sequence_benchmark(rows);
  nlohmann::json results = nlohmann::json::array();
  for (const auto& r : rows) {
    results.push_back({{"length_s", r.length_s}, {"segments", r.segments}, {"frames", r.frames},
                       {"seconds", r.seconds}, {"seconds_per_second", r.seconds_per_second},
                       {"rss_mb", r.rss_mb}, {"peak_rss_mb", r.peak_rss_mb}, {"seam_jerk_ratio", r.seam_jerk_ratio},
                       {"deterministic", r.deterministic}});
  }
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "sequence.json").string();
  nlohmann::json doc = {{"benchmark", "sequence"}, {"model", a.options.model_dir},
                        {"segment_seconds", a.options.segment_seconds},
                        {"machine", nlohmann::json::parse(machine_description_json())}, {"results", results}};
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
  train->callback([a] { run_guarded("bench train-tokenizer", [&] { run_train(*a); }); });

  auto t = std::make_shared<TrainBenchArgs>();
  t->tmt = true;
  t->batch = 32;
  t->window = 40;
  auto* tmt = bench->add_subcommand("train-tmt", "TMT training throughput (sequences/s)");
  tmt->add_option("--config", t->configs, "configs to time")->capture_default_str();
  tmt->add_option("--batch", t->batch, "sequences per step")->capture_default_str();
  tmt->add_option("--tokens", t->window, "tokens per person (the sequence is twice as long)")->capture_default_str();
  tmt->add_option("--steps", t->steps, "timed steps (after 2 warm-up steps)")->capture_default_str();
  tmt->add_option("--out", t->out, "folder for the JSON result")->capture_default_str();
  tmt->callback([t] { run_guarded("bench train-tmt", [&] { run_train(*t); }); });

  auto summary_dir = std::make_shared<std::string>("bench/results");
  auto* summary = bench->add_subcommand("summary", "rewrite <results>/summary.md from the results there");
  summary->add_option("--out", *summary_dir, "the results folder")->capture_default_str();
  summary->callback([summary_dir] {
    run_guarded("bench summary", [&] { std::cout << "wrote " << write_bench_summary(*summary_dir) << "\n"; });
  });

  auto g = std::make_shared<GenerateBenchArgs>();
  auto* gen = bench->add_subcommand("generate", "inference time per sentence (AITS), by stage, and throughput");
  gen->add_option("--model", g->model, "also time this trained model folder");
  gen->add_option("--config", g->configs, "configs timed with random weights")->capture_default_str();
  gen->add_option("--frames", g->options.frames, "frames per interaction")->capture_default_str();
  gen->add_option("--repeats", g->options.repeats, "timed sentences")->capture_default_str();
  gen->add_option("--out", g->out, "folder for the JSON result")->capture_default_str();
  gen->callback([g] { run_guarded("bench generate", [&] { run_generate(*g); }); });

  auto w = std::make_shared<WordNetBenchArgs>();
  auto* wn = bench->add_subcommand("wordnet", "the WordNet front end: load time and milliseconds per prompt");
  wn->add_option("--model", w->model, "the model whose vocabulary is read into (default: the bundled model)");
  wn->add_option("--repeats", w->repeats, "reads of each prompt")->capture_default_str();
  wn->add_option("--out", w->out, "folder for the JSON result")->capture_default_str();
  wn->callback([w] { run_guarded("bench wordnet", [&] { run_wordnet(*w); }); });
  add_bench_refine(*bench);
  add_bench_modifiers(*bench);
  add_bench_readings(*bench);

  auto sb = std::make_shared<SequenceBenchArgs>();
  auto* seq = bench->add_subcommand("sequence", "long interactions: time per generated second, memory, seams from 10 to 120 s");
  seq->add_option("--model", sb->options.model_dir, "the model folder (default: the bundled model)");
  seq->add_option("--lengths", sb->options.lengths, "total lengths in seconds")->capture_default_str();
  seq->add_option("--segment-seconds", sb->options.segment_seconds, "seconds per prompt")->capture_default_str();
  seq->add_option("--seed", sb->options.seed, "seed")->capture_default_str();
  add_sampling_options(*seq, sb->options.sampling);
  seq->add_option("--out", sb->out, "folder for sequence.json")->capture_default_str();
  seq->callback([sb] { run_guarded("bench sequence", [&] { run_sequence(*sb); }); });

  auto rb = std::make_shared<ReconstructionBenchArgs>();
  auto* recon = bench->add_subcommand(
      "reconstruction", "what a tokenizer keeps of the interaction: contacts, relation and wrist error of its reconstruction");
  recon->add_option("--tokenizer", rb->options.tokenizer, "a tokenizer.ckpt")->required();
  recon->add_option("--data", rb->options.data, "a data folder with kinds.tsv and contacts.tsv")->required();
  recon->add_option("--split", rb->options.split, "its split")->capture_default_str();
  recon->add_option("--max-clips", rb->options.max_clips, "at most this many clips")->capture_default_str();
  recon->add_option("--layers", rb->options.layers, "quantizer layers decoded (0: all)")->capture_default_str();
  recon->add_option("--out", rb->out, "folder for reconstruction.json")->capture_default_str();
  recon->callback([rb] { run_guarded("bench reconstruction", [&] { run_reconstruction(*rb); }); });

  auto c = std::make_shared<ContactBenchArgs>();
  auto* contacts = bench->add_subcommand(
      "contacts", "does the model make the contact its prompts name: contact rate, best-frame distance, pelvis distance");
  contacts->add_option("--model", c->options.model_dir, "the model folder (default: the bundled model)");
  contacts->add_option("--data", c->options.data, "data folder(s) whose contacts.tsv gives the kinds' contacts")
      ->required();
  contacts->add_option("--text", c->texts,
                       "a prompt (repeatable; default: a handshake, a high five and a hug prompt)");
  contacts->add_option("--kind", c->options.kinds,
                       "the data kind of each --text, in order (default: the kind whose captions match best)");
  contacts->add_option("--seeds", c->seeds, "seeds, e.g. 0-9 or 0,3,5-7")->capture_default_str();
  contacts->add_flag("--no-refine{false}", c->options.refine, "generate without the contact refinement");
  contacts->add_flag("--no-wordnet{false}", c->options.wordnet, "read the prompts word for word");
  contacts->add_option("--seconds", c->options.seconds, "length (default: estimated from the text)");
  add_sampling_options(*contacts, c->options.sampling);
  contacts->add_option("--out", c->out, "folder for contacts.json")->capture_default_str();
  contacts->callback([c] { run_guarded("bench contacts", [&] { run_contacts(*c); }); });
}

}  // namespace hitmm::cli
