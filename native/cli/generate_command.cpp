// hitmm generate / hitmm edit: the Pipeline from the command line.
#include <ATen/ATen.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "hitmm/core/errors.h"
#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/motion/interaction_io.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/motion/npy.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/sequence.h"

namespace hitmm::cli {

namespace {

namespace fs = std::filesystem;

// FILE.json -> FILE.json; FILE.bvh -> FILE_person1.bvh + FILE_person2.bvh; FILE.npy -> joints
// [2, T, 22, 3]. Variation v > 0 of several gets "_v<v>" before the extension.
std::vector<std::string> write_output(const Interaction& inter, const std::string& out, int64_t v, int64_t count) {
  const fs::path path(out);
  const std::string ext = path.extension().string();
  std::string stem = (path.parent_path() / path.stem()).string();
  if (count > 1) stem += "_v" + std::to_string(v + 1);
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  if (ext == ".json") {
    save_interaction_json(inter, stem + ".json");
    return {stem + ".json"};
  }
  if (ext == ".bvh") {
    std::vector<std::string> written;
    for (int p = 0; p < n_persons; ++p) {
      written.push_back(stem + "_person" + std::to_string(p + 1) + ".bvh");
      save_interaction_bvh(inter, p, written.back());
    }
    return written;
  }
  if (ext == ".npy") {
    write_npy(stem + ".npy", inter.joints);
    return {stem + ".npy"};
  }
  throw InvalidArgument("--out " + out + ": the extension must be .json, .bvh or .npy");
}

void check_out(const std::string& out) {
  const auto ext = fs::path(out).extension().string();
  if (ext != ".json" && ext != ".bvh" && ext != ".npy") {
    throw InvalidArgument("--out " + out + ": the extension must be .json, .bvh or .npy");
  }
}

void report(const GenerateResult& r, const std::string& out, double seconds) {
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (r.reading.changed()) std::cerr << "read as: " << r.reading.describe() << "\n";
  const int64_t count = static_cast<int64_t>(r.interactions.size());
  for (int64_t v = 0; v < count; ++v) {
    const auto& inter = r.interactions[static_cast<size_t>(v)];
    for (const auto& f : write_output(inter, out, v, count)) {
      std::cout << "wrote " << f << " (" << inter.n_frames() << " frames, "
                << inter.n_frames() / inter.fps << " s)\n";
    }
    const ClosestHands hands = closest_hands(inter.joints);
    std::printf("  hands closest: %.1f cm (person 1 %s, person 2 %s, frame %lld); pelvis distance median %.2f m\n",
                100.0 * hands.distance_m, joint_names[static_cast<size_t>(hands.joint_a)],
                joint_names[static_cast<size_t>(hands.joint_b)], static_cast<long long>(hands.frame),
                pelvis_distances(inter.joints).median().item<double>());
  }
  std::cout << "in " << seconds << " s\n";
}

void add_wordnet_flag(CLI::App& cmd, bool& wordnet) {
  cmd.add_flag_callback("--no-wordnet", [&wordnet] { wordnet = false; },
                        "read the text word for word: no WordNet for the words the model lacks");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --seed: digits only, in [0, max_seed] (CLI11 alone would read -1 as 2^64-1).
CLI::Validator seed_range() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const bool digits = !value.empty() && value.size() <= 19 && value.find_first_not_of("0123456789") == std::string::npos;
        if (digits && std::stoull(value) <= max_seed) return "";
        return "seed = " + value + " is outside the allowed range [0, " + std::to_string(max_seed) + "] (0 to 2^63-1)";
      },
      "SEED in [0, 2^63-1]");
}

// --progress: "progress <fraction> <stage>" lines on stderr, one per step, for a program running
// this command (the Blender add-on out of process); it cancels by ending the process.
ProgressCallback progress_lines(bool wanted) {
  if (!wanted) return {};
  return [](double fraction, const std::string& stage) {
    std::fprintf(stderr, "progress %.4f %s\n", fraction, stage.c_str());
    std::fflush(stderr);
    return true;
  };
}

void add_progress_flag(CLI::App& cmd, bool& wanted) {
  cmd.add_flag("--progress", wanted, "print \"progress <fraction> <stage>\" lines on stderr while it runs");
}

}  // namespace

void add_sampling_options(CLI::App& cmd, SamplingOptions& s) {
  cmd.add_option("--iterations", s.iterations, "TMT decoding iterations [1, 100]")->capture_default_str();
  cmd.add_option("--cfg-tmt", s.cfg_tmt, "guidance scale of the base layer [0, 50]")->capture_default_str();
  cmd.add_option("--cfg-trt", s.cfg_trt, "guidance scale of the residual layers [0, 50]")->capture_default_str();
  cmd.add_option("--temperature", s.temperature, "sampling temperature [0, 10]; 0 = most likely code")
      ->capture_default_str();
  cmd.add_option("--top-k", s.top_k, "sample among the k most likely codes (0 = all)")->capture_default_str();
  cmd.add_option("--choice-noise", s.choice_noise,
                 "Gumbel noise on which decoded codes are kept first [0, 50]; 0 = the surest")
      ->capture_default_str();
}

// The arguments of a sequence: --text A --then B ... with --seconds once (every segment) or once per
// segment, or --timeline FILE.
struct SequenceArgs {
  std::vector<std::string> then;
  std::vector<double> seconds;
  std::string timeline;
  bool any() const { return !then.empty() || !timeline.empty(); }
};

SequenceOptions sequence_options(const GenerateOptions& o, const SequenceArgs& a) {
  SequenceOptions s;
  s.seed = o.seed;
  s.wordnet = o.wordnet;
  s.sampling = o.sampling;
  s.refine = o.refine;
  if (!a.timeline.empty()) {
    if (!o.text.empty() || !a.then.empty() || !a.seconds.empty()) {
      throw InvalidArgument("--timeline gives every segment: leave out --text, --then and --seconds");
    }
    s.segments = read_timeline(a.timeline);
    return s;
  }
  std::vector<std::string> texts{o.text};
  texts.insert(texts.end(), a.then.begin(), a.then.end());
  if (a.seconds.size() > 1 && a.seconds.size() != texts.size()) {
    throw InvalidArgument("--seconds is given " + std::to_string(a.seconds.size()) + " times for " +
                          std::to_string(texts.size()) + " segments: give it once (every segment) or once per segment");
  }
  for (size_t i = 0; i < texts.size(); ++i) {
    SequenceSegment seg;
    seg.text = texts[i];
    if (!a.seconds.empty()) seg.seconds = a.seconds.size() == 1 ? a.seconds[0] : a.seconds[i];
    s.segments.push_back(seg);
  }
  return s;
}

void report_sequence(const GenerateResult& r, const std::string& out, double seconds) {
  report(r, out, seconds);
  for (const auto& s : r.interactions.front().segments) {
    std::cout << "  segment frames [" << s.first << ", " << s.end << ") " << s.persons << ": " << s.text << "\n";
  }
}

void add_generate_command(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  auto seq = std::make_shared<SequenceArgs>();
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("generate", "a two-person interaction from a sentence, or from a sequence of them");
  cmd->add_option("--text", o->text, "what the two people do (the first segment of a sequence)");
  cmd->add_option("--then", seq->then, "what they do next, on the same timeline (repeatable)");
  cmd->add_option("--timeline", seq->timeline,
                  "a sequence from a JSON file: [{\"text\", \"seconds\", \"persons\": both|first|second}]");
  auto* seconds = cmd->add_option("--seconds", seq->seconds,
                                  "duration (default: estimated from the text); with --then once, or once per segment");
  cmd->add_option("--frames", o->frames, "duration in frames at 30 fps")->excludes(seconds);
  cmd->add_option("--seed", o->seed, "the same seed gives the same interaction")->capture_default_str()->check(seed_range());
  cmd->add_option("--variations", o->variations, "how many interactions [1, 64]")->capture_default_str();
  cmd->add_option("--model", *model, "a model folder (default: the bundled model)");
  cmd->add_option("--out", *out, "FILE.json, FILE.bvh (one per person) or FILE.npy")->required();
  add_wordnet_flag(*cmd, o->wordnet);
  add_sampling_options(*cmd, o->sampling);
  auto no_refine = std::make_shared<bool>(false);
  cmd->add_flag("--no-refine", *no_refine, "leave out the contact refinement (hands closed by IK, feet locked)");
  auto progress = std::make_shared<bool>(false);
  add_progress_flag(*cmd, *progress);
  cmd->callback([o, seq, model, out, no_refine, progress] {
    run_guarded("generate", [&] {
      check_out(*out);
      o->refine = !*no_refine;
      if (seq->any()) {
        if (o->frames != 0 || o->variations != 1) {
          throw InvalidArgument("a sequence (--then, --timeline) takes --seconds, not --frames or --variations");
        }
        const auto options = sequence_options(*o, *seq);
        const auto t0 = std::chrono::steady_clock::now();
        auto pipeline = Pipeline::load(*model);
        options.validate(pipeline);
        report_sequence(generate_sequence(pipeline, options, progress_lines(*progress)), *out, seconds_since(t0));
        return;
      }
      if (o->text.empty()) throw InvalidArgument("--text is required (or --timeline FILE)");
      if (seq->seconds.size() > 1) throw InvalidArgument("--seconds is given more than once without --then");
      if (!seq->seconds.empty()) o->seconds = seq->seconds[0];
      const auto t0 = std::chrono::steady_clock::now();
      auto pipeline = Pipeline::load(*model);
      report(pipeline.generate(*o, progress_lines(*progress)), *out, seconds_since(t0));
    });
  });
}

void add_edit_command(CLI::App& app) {
  auto o = std::make_shared<EditOptions>();
  auto model = std::make_shared<std::string>();
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto persons = std::make_shared<std::string>("both");
  auto* cmd = app.add_subcommand("edit", "regenerate a time region of an interaction");
  cmd->add_option("--in", *in, "the interaction (.json, as hitmm generate writes it)")->required();
  cmd->add_option("--text", o->text, "what should happen in the region")->required();
  cmd->add_option("--from", o->start, "first frame of the region")->required();
  cmd->add_option("--to", o->end, "one past the last frame of the region")->required();
  cmd->add_option("--persons", *persons, "both, first or second (the other is kept)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "the same seed gives the same edit")->capture_default_str()->check(seed_range());
  cmd->add_option("--model", *model, "a model folder (default: the bundled model)");
  cmd->add_option("--out", *out, "FILE.json, FILE.bvh or FILE.npy")->required();
  add_wordnet_flag(*cmd, o->wordnet);
  add_sampling_options(*cmd, o->sampling);
  auto no_refine = std::make_shared<bool>(false);
  cmd->add_flag("--no-refine", *no_refine, "leave out the contact refinement inside the region");
  auto no_approach = std::make_shared<bool>(false);
  cmd->add_flag("--no-approach", *no_approach,
                "edit where the persons stand even when the text stands them closer (no walk up first)");
  auto progress = std::make_shared<bool>(false);
  add_progress_flag(*cmd, *progress);
  cmd->callback([o, model, in, out, persons, no_refine, no_approach, progress] {
    run_guarded("edit", [&] {
      check_out(*out);
      o->refine = !*no_refine;
      o->approach = !*no_approach;
      o->persons = parse_edit_persons(*persons);
      const auto t0 = std::chrono::steady_clock::now();
      auto source = load_interaction_json(*in);
      auto pipeline = Pipeline::load(*model);
      report(pipeline.edit(source, *o, progress_lines(*progress)), *out, seconds_since(t0));
    });
  });
}

}  // namespace hitmm::cli
