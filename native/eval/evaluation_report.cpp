#include <cctype>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "hitmm/eval/evaluation.h"

namespace hitmm {

namespace {

using Json = nlohmann::json;

Json to_json(const MeanCi& v) { return Json{{"mean", v.mean}, {"ci95", v.ci95}}; }

Json to_json(const PhysicalMetrics& p) {
  return Json{{"foot_slide_cm_per_frame", p.foot_slide_cm}, {"ground_penetration_cm", p.penetration_cm},
              {"interpenetration_frames", p.interpenetration}, {"jitter_m_per_s3", p.jitter},
              {"swap_rate", p.swapped}};
}

Json to_json(const KindAccuracy& k) {
  Json j{{"kind", k.kind},
         {"clips", k.clips},
         {"pelvis_distance_error_cm", k.pelvis_error_cm},
         {"facing_error_deg", k.facing_error_deg},
         {"interpenetration", k.interpenetration},
         {"pelvis_distance_m", k.pelvis_distance_m}};
  if (k.contact_kind) {
    j["contact_rate"] = k.contact_rate;
    j["best_distance_median_cm"] = k.best_median_cm;
    j["best_distance_p90_cm"] = k.best_p90_cm;
    j["onset_error"] = k.onset_error;
    j["onset_clips"] = k.onset_clips;
  }
  return j;
}

std::string fixed(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

Json sampling_json(const SamplingOptions& s) {
  return Json{{"iterations", s.iterations}, {"cfg_tmt", s.cfg_tmt},   {"cfg_trt", s.cfg_trt},
              {"temperature", s.temperature}, {"top_k", s.top_k}, {"choice_noise", s.choice_noise}};
}

std::string number(double v) {  // as short as it reads: 2, 2.5, 0.75
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// The kinds of the report's rows, in order, with the ground truth's clip count.
std::vector<std::pair<std::string, int64_t>> report_kinds(const std::vector<MetricsRow>& rows, bool contact_only) {
  std::vector<std::pair<std::string, int64_t>> out;
  if (rows.empty()) return out;
  for (const auto& k : rows.front().accuracy) {
    if (!contact_only || k.contact_kind) out.emplace_back(k.kind, k.clips);
  }
  return out;
}

const KindAccuracy* find_kind(const MetricsRow& row, const std::string& kind) {
  for (const auto& k : row.accuracy)
    if (k.kind == kind) return &k;
  return nullptr;
}

// One table: a row per kind, a column per method, `cell` formatting one kind of one method.
template <class Cell>
void accuracy_table(std::ostringstream& md, const std::vector<MetricsRow>& rows, bool contact_only,
                    const std::string& title, Cell cell) {
  const auto kinds = report_kinds(rows, contact_only);
  if (kinds.empty()) return;
  md << "\n| " << title;
  for (const auto& r : rows) md << " | " << r.name;
  md << " |\n|---";
  for (size_t i = 0; i < rows.size(); ++i) md << "|---";
  md << "|\n";
  for (const auto& [kind, clips] : kinds) {
    md << "| " << kind << " (" << clips << ")";
    for (const auto& r : rows) {
      const KindAccuracy* k = find_kind(r, kind);
      md << " | " << (k ? cell(*k) : std::string("-"));
    }
    md << " |\n";
  }
}

}  // namespace

std::string EvaluationReport::to_json() const {
  Json rows_json = Json::array();
  for (const auto& r : rows) {
    Json j{{"name", r.name},
           {"r_precision_top1", hitmm::to_json(r.top1)},
           {"r_precision_top2", hitmm::to_json(r.top2)},
           {"r_precision_top3", hitmm::to_json(r.top3)},
           {"fid", hitmm::to_json(r.fid)},
           {"mm_dist", hitmm::to_json(r.mm_dist)},
           {"diversity", hitmm::to_json(r.diversity)},
           {"physics", hitmm::to_json(r.physics)}};
    Json accuracy = Json::array();
    for (const auto& k : r.accuracy) accuracy.push_back(hitmm::to_json(k));
    j["interaction_accuracy"] = accuracy;
    if (r.has_mmodality) j["mmodality"] = hitmm::to_json(r.mmodality);
    rows_json.push_back(j);
  }
  Json edits_json = Json::array();
  for (const auto& e : edits) {
    edits_json.push_back(Json{{"task", e.task},
                              {"from", e.from},
                              {"to", e.to},
                              {"clips", e.clips},
                              {"r_precision_top3", hitmm::to_json(e.top3)},
                              {"fid", hitmm::to_json(e.fid)},
                              {"mm_dist", hitmm::to_json(e.mm_dist)},
                              {"diversity", hitmm::to_json(e.diversity)},
                              {"seam_jerk_ratio", hitmm::to_json(e.seam_jerk_ratio)},
                              {"ground_truth_seam_jerk_ratio", e.ground_truth_seam_ratio}});
  }
  Json edit_accuracy_json = Json::array();
  for (const auto& e : edit_accuracy) {
    edit_accuracy_json.push_back(Json{{"persons", e.persons},
                                      {"where", e.where},
                                      {"seconds", e.seconds},
                                      {"clips", e.clips},
                                      {"r_precision_top3", e.top3},
                                      {"whole_r_precision_top3", e.whole_top3},
                                      {"contact_clips", e.contact_clips},
                                      {"contact_rate", e.contact_rate},
                                      {"whole_contact_rate", e.whole_contact_rate},
                                      {"action_gradings", e.action_gradings},
                                      {"action_rate", e.action_rate},
                                      {"whole_action_rate", e.whole_action_rate},
                                      {"seam_jerk_ratio", e.seam_jerk_ratio},
                                      {"pelvis_error_cm", e.pelvis_error_cm},
                                      {"outside_unchanged", e.outside_unchanged}});
  }
  Json sequences_json = Json::array();
  for (const auto& q : sequences) {
    sequences_json.push_back(Json{{"clips", q.clips},
                                  {"r_precision_top3", q.top3},
                                  {"single_r_precision_top3", q.single_top3},
                                  {"contact_clips", q.contact_clips},
                                  {"contact_rate", q.contact_rate},
                                  {"single_contact_rate", q.single_contact_rate},
                                  {"seam_jerk_ratio", q.seam_jerk_ratio},
                                  {"ground_truth_seam_jerk_ratio", q.ground_truth_seam_ratio}});
  }
  Json j{{"format", "hitmm.eval"},
         {"version", 1},
         {"model", model},
         {"evaluator", evaluator},
         {"split", split},
         {"sampling", sampling_json(sampling)},
         {"refine", refine},
         {"wordnet", wordnet},
         {"clips", clips},
         {"batch_size", batch_size},
         {"repetitions", repetitions},
         {"rows", rows_json},
         {"editing", edits_json},
         {"edit_accuracy", edit_accuracy_json},
         {"sequences", sequences_json},
         {"seconds", seconds}};
  return j.dump(2) + "\n";
}

std::string EvaluationReport::to_markdown() const {
  std::ostringstream md;
  std::string split_name = split;  // "val" -> "Val"
  if (!split_name.empty()) {
    split_name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(split_name[0])));
  }
  md << split_name << " split: " << clips << " clips; R-precision batch " << batch_size << "; mean of " << repetitions
     << " repetitions ± 95% confidence interval. Sampling: --iterations " << sampling.iterations << " --cfg-tmt "
     << number(sampling.cfg_tmt) << " --cfg-trt " << number(sampling.cfg_trt) << " --temperature "
     << number(sampling.temperature) << " --top-k " << sampling.top_k << " --choice-noise "
     << number(sampling.choice_noise) << (refine ? "" : " --no-refine") << (wordnet ? "" : " --no-wordnet") << ".\n\n";
  md << "| Methods | R Precision Top 1↑ | Top 2↑ | Top 3↑ | FID↓ | MM Dist↓ | Diversity→ | MModality↑ |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md << "| " << r.name << " | " << format_mean_ci(r.top1) << " | " << format_mean_ci(r.top2) << " | "
       << format_mean_ci(r.top3) << " | " << format_mean_ci(r.fid) << " | " << format_mean_ci(r.mm_dist) << " | "
       << format_mean_ci(r.diversity) << " | " << (r.has_mmodality ? format_mean_ci(r.mmodality) : "-") << " |\n";
  }
  md << "\n| Methods | Foot slide (cm/frame)↓ | Ground penetration (cm)↓ | Interpenetration (frames)↓ | "
        "Jitter (m/s³)→ | Swap rate↓ |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const auto& p = r.physics;
    md << "| " << r.name << " | " << fixed(p.foot_slide_cm) << " | " << fixed(p.penetration_cm) << " | "
       << fixed(p.interpenetration) << " | " << fixed(p.jitter, 1) << " | " << fixed(p.swapped) << " |\n";
  }
  if (!rows.empty() && !rows.front().accuracy.empty()) {
    md << "\nInteraction accuracy per kind (clips), each motion against the data's clip: the kind's defining "
          "contact (its joints within 5 cm, 10 cm trunk to trunk, beyond the data's own gap while touching (a hand on "
          "a chest touches at the surface), at its height in the data, for half its contact "
          "duration there), the onset error as a fraction of the clip; the pelvis-to-pelvis distance and the facing "
          "against the data's over time; the fraction of frames whose trunks come within 20 cm.\n";
  }
  accuracy_table(md, rows, true, "Contact: rate↑ · best-frame distance median / p90 (cm)↓ · onset error↓",
                 [](const KindAccuracy& k) {
                   return fixed(k.contact_rate, 2) + " · " + fixed(k.best_median_cm, 1) + " / " +
                          fixed(k.best_p90_cm, 1) + " · " + fixed(k.onset_error, 2);
                 });
  accuracy_table(md, rows, false, "Relation: pelvis distance error (cm)↓ · facing error (°)↓ · interpenetration↓",
                 [](const KindAccuracy& k) {
                   return fixed(k.pelvis_error_cm, 1) + " · " + fixed(k.facing_error_deg, 1) + " · " +
                          fixed(k.interpenetration, 3);
                 });
  if (!edits.empty()) {
    md << "\n| Editing (" << edits.front().clips << " clips) | Region | R Precision Top 3↑ | FID↓ | MM Dist↓ | "
          "Diversity→ | Seam jerk ratio (ground truth) |\n|---|---|---|---|---|---|---|\n";
    for (const auto& e : edits) {
      md << "| " << e.task << " | " << fixed(100 * e.from, 0) << "–" << fixed(100 * e.to, 0) << "% | "
         << format_mean_ci(e.top3) << " | " << format_mean_ci(e.fid) << " | " << format_mean_ci(e.mm_dist) << " | "
         << format_mean_ci(e.diversity) << " | " << format_mean_ci(e.seam_jerk_ratio, 2) << " ("
         << fixed(e.ground_truth_seam_ratio, 2) << ") |\n";
    }
  }
  if (!edit_accuracy.empty()) {
    md << "\n| Edit accuracy (" << edit_accuracy.front().clips
       << " clips; new text: the caption of a clip of another kind) | Region | R Precision Top 3↑ (whole "
          "generation) | Contact rate↑ (whole generation; clips) | Action rate↑ (whole generation; persons) | Seam "
          "jerk ratio | Outside kept |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& e : edit_accuracy) {
      const bool reaction = e.persons == "reaction";
      md << "| " << (reaction ? "reaction: person 2 regenerated, person 1 kept (vs the data)" : e.persons) << " | "
         << (reaction ? "whole clip" : e.where + " " + fixed(e.seconds, 0) + " s") << " | " << fixed(e.top3, 3)
         << " (" << fixed(e.whole_top3, 3) << ") | " << fixed(e.contact_rate, 2) << " ("
         << fixed(e.whole_contact_rate, 2) << "; " << e.contact_clips << ") | " << fixed(e.action_rate, 2) << " ("
         << fixed(e.whole_action_rate, 2) << "; " << e.action_gradings << ") | "
         << (reaction ? "pelvis error " + fixed(e.pelvis_error_cm, 1) + " cm" : fixed(e.seam_jerk_ratio, 2)) << " | "
         << (e.outside_unchanged ? "yes" : "NO") << " |\n";
    }
  }
  for (const auto& q : sequences) {
    md << "\n| Sequences (" << q.clips
       << " clips: another kind's caption, then the clip's) | R Precision Top 3↑ (single generation) | Contact rate↑ "
          "(single generation; clips) | Seam jerk ratio (ground truth) |\n|---|---|---|---|\n"
       << "| second segment | " << fixed(q.top3, 3) << " (" << fixed(q.single_top3, 3) << ") | "
       << fixed(q.contact_rate, 2) << " (" << fixed(q.single_contact_rate, 2) << "; " << q.contact_clips << ") | "
       << fixed(q.seam_jerk_ratio, 2) << " (" << fixed(q.ground_truth_seam_ratio, 2) << ") |\n";
  }
  return md.str();
}

}  // namespace hitmm
