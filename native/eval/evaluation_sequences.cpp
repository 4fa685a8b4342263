// The sequences table of `hitmm eval` (evaluation.h): does a prompt that follows another on one
// timeline (sample/sequence.h) do what it says as well as the same prompt generated alone? For
// the first sequence_clips test clips: the caption of the next clip of another kind (its length,
// at most 4 s), then the clip's own caption at the clip's length; the second segment is graded by
// the evaluator against the clip's caption and by the clip kind's defining contact, beside a
// single generation of that caption at that length; the seam jerk ratio at the border beside the
// data's at the same frame of its clips.
#include <torch/torch.h>

#include <algorithm>

#include "evaluation_phases.h"
#include "hitmm/eval/metrics.h"
#include "hitmm/sample/sequence.h"

namespace hitmm::evaluation {

namespace {

constexpr int64_t max_first_frames = 120;

}  // namespace

std::vector<SequenceRow> grade_sequences(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng,
                                         const Say& say) {
  std::vector<SequenceRow> out;
  const size_t n = s.usable.size();
  std::vector<int64_t> rows;
  std::vector<at::Tensor> segment_features, single_features;
  int64_t contact_clips = 0, contact = 0, single_contact = 0;
  double seams = 0, gt_seams = 0;
  for (size_t k = 0; k < n && static_cast<int64_t>(rows.size()) < o.sequence_clips; ++k) {
    const size_t d = next_of_another_kind(s, k);
    if (d == k) break;  // one kind only
    const size_t i = s.usable[k], j = s.usable[d];
    const int64_t first = std::min(s.clips.frames[j], max_first_frames), second = s.clips.frames[i];
    SequenceOptions so;
    so.segments = {{s.clips.captions[j], first / s.pipeline.fps()}, {s.clips.captions[i], second / s.pipeline.fps()}};
    so.seed = clip_seed(o.seed + 7, 0, i);
    so.sampling = o.sampling;
    so.refine = o.refine;
    so.wordnet = o.wordnet;
    const Interaction made = generate_sequence(s.pipeline, so).interactions.front();
    const InteractionSegment& seg = made.segments.at(1);
    const auto joints = made.joints.slice(1, seg.first, seg.end);  // [2, second, 22, 3]
    segment_features.push_back(evaluator_features(joints, made.rotations.slice(1, seg.first, seg.end)));
    GenerateOptions go;
    go.text = s.clips.captions[i];
    go.frames = seg.end - seg.first;
    go.seed = so.seed;
    go.sampling = o.sampling;
    go.refine = o.refine;
    go.wordnet = o.wordnet;
    const Interaction single = s.pipeline.generate(go).interactions.front();
    single_features.push_back(evaluator_features(single.joints, single.rotations));
    if (const KindContactSpec* spec = s.spec(k)) {
      ++contact_clips;
      contact += measure_contact(joints, *spec).happened ? 1 : 0;
      single_contact += measure_contact(single.joints, *spec).happened ? 1 : 0;
    }
    seams += seam_ratio(made.joints, seg.first, made.n_frames());
    const int64_t at = std::min(first, s.clips.frames[i] - 4);
    gt_seams += seam_ratio(s.clips.joints[i], at, s.clips.frames[i]);
    rows.push_back(static_cast<int64_t>(k));
  }
  if (rows.size() < 3) return out;
  const auto text = s.text.index_select(0, torch::tensor(rows));  // [N, E]
  const int64_t batch = std::min<int64_t>(o.batch_size, text.size(0));
  SequenceRow row;
  row.clips = static_cast<int64_t>(rows.size());
  row.top3 = r_precision(text, s.evaluator->embed_motions(segment_features), batch, rng)[2];
  row.single_top3 = r_precision(text, s.evaluator->embed_motions(single_features), batch, rng)[2];
  row.contact_clips = contact_clips;
  row.contact_rate = contact_clips ? static_cast<double>(contact) / static_cast<double>(contact_clips) : 0.0;
  row.single_contact_rate =
      contact_clips ? static_cast<double>(single_contact) / static_cast<double>(contact_clips) : 0.0;
  row.seam_jerk_ratio = seams / static_cast<double>(row.clips);
  row.ground_truth_seam_ratio = gt_seams / static_cast<double>(row.clips);
  out.push_back(row);
  say("sequences: second segment top-3 " + std::to_string(row.top3) + " (single " + std::to_string(row.single_top3) +
      "), contact " + std::to_string(row.contact_rate) + " (single " + std::to_string(row.single_contact_rate) +
      "), seam jerk ratio " + std::to_string(row.seam_jerk_ratio) + " (data " +
      std::to_string(row.ground_truth_seam_ratio) + ")");
  return out;
}

}  // namespace hitmm::evaluation
