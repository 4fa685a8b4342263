// The editing table of `hitmm eval` (evaluation.h): each region regenerated from the clip's own
// caption, graded against the ground truth, and the jerk at its seams.
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "evaluation_phases.h"
#include "hitmm/motion/interaction.h"

namespace hitmm::evaluation {

namespace {

// Per-frame jerk magnitude, mean over persons and joints: joints [2, T, 22, 3] -> [T - 3];
// entry t covers frames t .. t + 3.
at::Tensor frame_jerk(const at::Tensor& joints) {
  return joints.diff(1, 1).diff(1, 1).diff(1, 1).norm(2, 3).mean(std::vector<int64_t>{0, 2}).to(torch::kDouble);
}

struct EditTask {
  const char* name;
  double from, to;
};
constexpr EditTask edit_tasks[] = {{"prefix", 0.0, 0.25}, {"in-between", 0.25, 0.75}, {"suffix", 0.75, 1.0}};
constexpr int64_t min_edit_frames = 60;

// The clips long enough to edit: their indices, their rows among the usable clips, and the
// clips as the Pipeline edits them.
struct Editable {
  std::vector<size_t> clips;
  std::vector<int64_t> rows;
  std::vector<Interaction> sources;
};

Editable editable_clips(const Setup& s, int64_t limit) {
  Editable e;
  for (size_t k = 0; k < s.usable.size() && static_cast<int64_t>(e.clips.size()) < limit; ++k) {
    const size_t i = s.usable[k];
    if (s.clips.frames[i] < min_edit_frames) continue;
    e.clips.push_back(i);
    e.rows.push_back(static_cast<int64_t>(k));
    e.sources.push_back(Interaction::from_joints(s.clips.joints[i], s.clips.captions[i], -1, s.pipeline.fps()));
  }
  return e;
}

EditRow grade_task(const Setup& s, const EvaluationOptions& o, const EditTask& task, const Editable& e,
                   const at::Tensor& edit_text, std::mt19937_64& rng) {
  EditRow row;
  row.task = task.name;
  row.from = task.from;
  row.to = task.to;
  row.clips = static_cast<int64_t>(e.clips.size());
  Series series;
  std::vector<double> gt_seams;
  for (int64_t r = 0; r < o.edit_repetitions; ++r) {
    std::vector<at::Tensor> features;
    for (size_t k = 0; k < e.clips.size(); ++k) {
      const size_t i = e.clips[k];
      const int64_t t = s.clips.frames[i];
      EditOptions eo;
      eo.text = s.clips.captions[i];
      eo.start = static_cast<int64_t>(std::llround(task.from * t));
      eo.end = static_cast<int64_t>(std::llround(task.to * t));
      eo.seed = clip_seed(o.seed + 2, r, i);
      eo.sampling = o.sampling;
      eo.refine = o.refine;
      eo.wordnet = o.wordnet;
      const auto edited = s.pipeline.edit(e.sources[k], eo).interactions.front();
      features.push_back(evaluator_features(edited.joints, edited.rotations));
      series.seam.push_back(seam_ratio(edited.joints, eo.start, eo.end));
      if (r == 0) gt_seams.push_back(seam_ratio(s.clips.joints[i], eo.start, eo.end));
    }
    series.add(grade(edit_text, s.evaluator->embed_motions(features), s.gt, o, rng));
  }
  row.top3 = mean_ci(series.top3);
  row.fid = mean_ci(series.fid);
  row.mm_dist = mean_ci(series.mm);
  row.diversity = mean_ci(series.div);
  row.seam_jerk_ratio = mean_ci(series.seam);
  row.ground_truth_seam_ratio = mean_ci(gt_seams).mean;
  return row;
}

}  // namespace

// Jerk of the windows straddling the region's inner borders / jerk of the windows inside it.
double seam_ratio(const at::Tensor& joints, int64_t start, int64_t end) {
  auto jerk = frame_jerk(joints);
  const int64_t n = jerk.size(0);
  double seam = 0.0;
  int64_t seam_count = 0;
  for (int64_t border : {start, end}) {
    if (border <= 0 || border >= joints.size(1)) continue;  // not an inner border
    for (int64_t t = std::max<int64_t>(0, border - 3); t <= std::min(n - 1, border - 1); ++t) {
      seam += jerk[t].item<double>();
      ++seam_count;
    }
  }
  const int64_t lo = start, hi = std::min(n, end - 3);  // windows wholly inside [start, end)
  if (seam_count == 0 || hi <= lo) return 1.0;
  const double inside = jerk.slice(0, lo, hi).mean().item<double>();
  return inside > 0 ? (seam / seam_count) / inside : 1.0;
}

std::vector<EditRow> grade_edits(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng, const Say& say) {
  const Editable e = editable_clips(s, o.edit_clips);
  std::vector<EditRow> out;
  if (e.clips.size() < 3) return out;
  const auto edit_text = s.text.index_select(0, torch::tensor(e.rows));  // [N_edit, E]
  for (const auto& task : edit_tasks) {
    out.push_back(grade_task(s, o, task, e, edit_text, rng));
    say(std::string("editing ") + task.name + ": top-3 " + std::to_string(out.back().top3.mean) +
        ", seam jerk ratio " + std::to_string(out.back().seam_jerk_ratio.mean));
  }
  return out;
}

}  // namespace hitmm::evaluation
