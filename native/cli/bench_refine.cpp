// hitmm bench contacts: the contact figures of a model with and without contact refinement, for
// handshake, high five and hug prompts over seeds: the closest the right hands come (and the
// chests, for hugs), foot sliding, trunk interpenetration and jitter (physical_metrics.h), and the time
// the refinement takes. Each clip is generated once without refinement and then refined exactly as
// the Pipeline does (refine_contacts with the default options).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <ATen/ATen.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hitmm/eval/physical_metrics.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/runtime.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/contact_refinement.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm::cli {

namespace {

struct ContactBenchArgs {
  std::string model;
  std::vector<std::string> prompts{"two people shake hands", "two people give each other a high five",
                                   "two people hug"};
  int64_t seeds = 10;
  double seconds = 4.0;
  std::string out = "bench/results";
};

// The smallest distance over the frames between joint j of person 1 and joint k of person 2.
double closest(const Interaction& x, int j, int k) {
  return (x.joints[0].select(1, j) - x.joints[1].select(1, k)).norm(2, -1).min().item<double>();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Figures {
  std::vector<double> hands, chests, slide, overlap, jitter;
  void add(const Interaction& x) {
    hands.push_back(closest(x, r_wrist, r_wrist));
    chests.push_back(closest(x, spine3, spine3));
    const PhysicalMetrics m = measure_physics(x.joints, x.fps);
    slide.push_back(m.foot_slide_cm);
    overlap.push_back(m.interpenetration);
    jitter.push_back(m.jitter);
  }
  nlohmann::json json() const {
    return {{"right_hands_m", hands}, {"chests_m", chests}, {"foot_slide_cm", slide}, {"interpenetration", overlap}, {"jitter", jitter},
            {"right_hands_median_m", median(hands)}, {"chests_median_m", median(chests)},
            {"foot_slide_mean_cm", mean(slide)}, {"interpenetration_mean", mean(overlap)},
            {"jitter_mean", mean(jitter)}};
  }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
};

void run_contacts(const ContactBenchArgs& a) {
  if (a.seeds < 1 || a.seeds > 1000) throw InvalidArgument("--seeds must be in [1, 1000]");
  const Pipeline pipeline = Pipeline::load(a.model);
  nlohmann::json results = nlohmann::json::array();
  std::vector<double> refine_ms;
  std::cout << std::fixed << std::setprecision(3)
            << "prompt | right hands closest (m, median over seeds) raw -> refined | chests raw -> refined | "
               "foot slide (cm/frame) raw -> refined | interpenetration raw -> refined | jitter (m/s^3) raw -> refined\n";
  for (const std::string& prompt : a.prompts) {
    Figures raw, refined;
    int64_t n_contacts = 0;
    for (int64_t seed = 0; seed < a.seeds; ++seed) {
      GenerateOptions o;
      o.text = prompt;
      o.seconds = a.seconds;
      o.seed = static_cast<uint64_t>(seed);
      o.refine = false;
      const Interaction x = pipeline.generate(o).interactions.at(0);
      const auto t0 = std::chrono::steady_clock::now();
      RefineReport report;
      const Interaction y = refine_contacts(x, {}, &report);
      refine_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      n_contacts += static_cast<int64_t>(report.contacts.size());
      raw.add(x);
      refined.add(y);
    }
    std::cout << prompt << " | " << median(raw.hands) << " -> " << median(refined.hands) << " | "
              << median(raw.chests) << " -> " << median(refined.chests) << " | " << Figures::mean(raw.slide) << " -> "
              << Figures::mean(refined.slide) << " | " << Figures::mean(raw.overlap) << " -> "
              << Figures::mean(refined.overlap) << " | " << Figures::mean(raw.jitter) << " -> "
              << Figures::mean(refined.jitter) << "  (" << n_contacts << " contact windows)\n";
    results.push_back({{"prompt", prompt}, {"raw", raw.json()}, {"refined", refined.json()}, {"contact_windows", n_contacts}});
  }
  std::cout << "refinement: " << Figures::mean(refine_ms) << " ms per clip (mean), "
            << *std::max_element(refine_ms.begin(), refine_ms.end()) << " ms at most\n";
  std::filesystem::create_directories(a.out);
  const auto path = (std::filesystem::path(a.out) / "refine.json").string();
  nlohmann::json doc = {{"benchmark", "refine"},
                        {"machine", nlohmann::json::parse(machine_description_json())},
                        {"model", pipeline.model().dir},
                        {"seconds", a.seconds},
                        {"seeds", a.seeds},
                        {"refine_ms_mean", Figures::mean(refine_ms)},
                        {"results", results}};
  write_file_atomic(path, doc.dump(2) + "\n");
  std::cout << "wrote " << path << "\n";
}

}  // namespace

void add_bench_refine(CLI::App& bench) {
  auto a = std::make_shared<ContactBenchArgs>();
  auto* cmd = bench.add_subcommand("refine", "the contact refinement stage: contact distances, foot sliding and jitter with and without it");
  cmd->add_option("--model", a->model, "a model folder (default: the bundled model)");
  cmd->add_option("--prompt", a->prompts, "prompts (repeatable)")->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "seeds 0 .. N-1")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "length of each clip")->capture_default_str();
  cmd->add_option("--out", a->out, "folder for refine.json")->capture_default_str();
  cmd->callback([a] { run_guarded("bench refine", [&] { run_contacts(*a); }); });
}

}  // namespace hitmm::cli
