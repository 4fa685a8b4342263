#include "hitmm/data/action_specs.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hitmm/core/errors.h"
#include "hitmm/data/contact_specs.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

struct Flat {
  double x = 0, z = 0;
};
Flat flat(const at::TensorAccessor<double, 3>& p, int64_t t, int j) { return {p[t][j][0], p[t][j][2]}; }
Flat unit_toward(Flat from, Flat to) {
  const double dx = to.x - from.x, dz = to.z - from.z, n = std::hypot(dx, dz);
  return n > 1e-9 ? Flat{dx / n, dz / n} : Flat{0, 0};
}
double dot(Flat a, Flat b) { return a.x * b.x + a.z * b.z; }

}  // namespace

const char* action_measure_name(ActionMeasure m) {
  static const char* names[n_action_measures] = {"hand_above_head", "foot_raised",     "head_drop", "toward_other",
                                                 "away_from_other", "hand_reach", "speed"};
  return names[static_cast<size_t>(m)];
}

std::array<double, n_action_measures> action_measures(const at::Tensor& joints, int person, double fps) {
  if (joints.dim() != 4 || joints.size(0) != 2 || joints.size(1) < 1 || joints.size(2) != 22 || joints.size(3) != 3) {
    throw InvalidArgument("action measures need joints [2, T >= 1, 22, 3]");
  }
  if (person != 0 && person != 1) throw InvalidArgument("action measures: person must be 0 or 1");
  const at::Tensor j = joints.to(at::kDouble).contiguous();
  const auto all = j.accessor<double, 4>();
  const auto me = all[person], other = all[1 - person];
  const int64_t T = j.size(1);
  std::array<double, n_action_measures> m{};
  double top_head = -1e9, low_head = 1e9, hand = -1e9, foot = 0, reach = -1e9, path = 0;
  for (int64_t t = 0; t < T; ++t) {
    const double h = me[t][head][1];
    top_head = std::max(top_head, h);
    low_head = std::min(low_head, h);
    hand = std::max({hand, me[t][l_wrist][1] - h, me[t][r_wrist][1] - h});
    foot = std::max(foot, std::abs(me[t][l_ankle][1] - me[t][r_ankle][1]));
    const Flat root = flat(me, t, pelvis), dir = unit_toward(root, flat(other, t, pelvis));
    for (const int w : {l_wrist, r_wrist}) {
      const Flat hand_at = flat(me, t, w);
      reach = std::max(reach, dot({hand_at.x - root.x, hand_at.z - root.z}, dir));
    }
    if (t > 0) {
      const Flat before = flat(me, t - 1, pelvis);
      path += std::hypot(root.x - before.x, root.z - before.z);
    }
  }
  const int64_t span = std::max<int64_t>(1, std::min<int64_t>(T - 1, std::llround(fps)));
  double toward = 0, away = 0;
  for (int64_t t = 0; t + span < T; ++t) {
    const Flat from = flat(me, t, pelvis), to = flat(me, t + span, pelvis);
    const double moved = dot({to.x - from.x, to.z - from.z}, unit_toward(from, flat(other, t, pelvis)));
    toward = std::max(toward, moved);
    away = std::max(away, -moved);
  }
  m[static_cast<size_t>(ActionMeasure::hand_above_head)] = hand;
  m[static_cast<size_t>(ActionMeasure::foot_raised)] = foot;
  m[static_cast<size_t>(ActionMeasure::head_drop)] = top_head - low_head;
  m[static_cast<size_t>(ActionMeasure::toward_other)] = toward;
  m[static_cast<size_t>(ActionMeasure::away_from_other)] = away;
  m[static_cast<size_t>(ActionMeasure::hand_reach)] = reach;
  m[static_cast<size_t>(ActionMeasure::speed)] = T > 1 ? path * fps / static_cast<double>(T - 1) : 0.0;
  return m;
}

namespace {

double rate_at_or_above(const std::vector<double>& values, double threshold) {
  if (values.empty()) return 0.0;
  const auto n = std::count_if(values.begin(), values.end(), [&](double v) { return v >= threshold; });
  return static_cast<double>(n) / static_cast<double>(values.size());
}

// The best threshold of one measure: the kind's value maximising kind rate - others' rate.
ActionSpec best_threshold(std::vector<double> kind_values, const std::vector<double>& others) {
  ActionSpec best;
  double margin = -1.0;
  std::sort(kind_values.begin(), kind_values.end());
  for (double threshold : kind_values) {
    const double k = rate_at_or_above(kind_values, threshold), o = rate_at_or_above(others, threshold);
    if (k - o > margin) {
      margin = k - o;
      best.threshold = threshold;
      best.kind_rate = k;
      best.others_rate = o;
    }
  }
  return best;
}

}  // namespace

std::map<std::string, KindActionSpecs> derive_action_specs(
    const std::vector<std::array<std::array<double, n_action_measures>, 2>>& measures,
    const std::vector<std::string>& kinds) {
  if (measures.size() != kinds.size()) throw InvalidArgument("action specs: one kind per clip is needed");
  std::map<std::string, std::vector<size_t>> clips_of;
  for (size_t c = 0; c < kinds.size(); ++c) clips_of[kinds[c]].push_back(c);
  std::map<std::string, KindActionSpecs> out;
  for (const auto& [kind, clips] : clips_of) {
    KindActionSpecs& specs = out[kind];
    if (static_cast<int64_t>(clips.size()) < min_action_clips) continue;
    for (int p = 0; p < 2; ++p) {
      std::optional<ActionSpec> chosen;
      for (size_t m = 0; m < n_action_measures; ++m) {
        std::vector<double> mine, others;
        for (size_t c = 0; c < kinds.size(); ++c) (kinds[c] == kind ? mine : others).push_back(measures[c][p][m]);
        if (others.empty()) continue;
        ActionSpec s = best_threshold(mine, others);
        const double margin = s.kind_rate - s.others_rate;
        if (margin < min_action_margin || (chosen && margin <= chosen->kind_rate - chosen->others_rate)) continue;
        s.kind = kind;
        s.person = p;
        s.measure = static_cast<ActionMeasure>(m);
        s.clips = static_cast<int64_t>(clips.size());
        chosen = s;
      }
      specs[p] = chosen;
    }
  }
  return out;
}

std::map<std::string, KindActionSpecs> derive_action_specs(const std::vector<std::string>& roots, double fps) {
  std::vector<std::array<std::array<double, n_action_measures>, 2>> measures;
  std::vector<std::string> kinds;
  for (const auto& root : roots) {
    std::map<std::string, int64_t> taken;
    for (const auto& [id, kind] : read_data_kinds(root).kind_of) {  // ids in sorted order
      if (taken[kind]++ >= action_clips_per_kind) continue;
      const at::Tensor joints = read_interhuman_joints(root, id);
      if (joints.size(1) < 2 || !joints.isfinite().all().item<bool>()) continue;
      measures.push_back({action_measures(joints, 0, fps), action_measures(joints, 1, fps)});
      kinds.push_back(kind);
    }
  }
  return derive_action_specs(measures, kinds);
}

bool action_happens(const at::Tensor& joints, const ActionSpec& spec, double fps) {
  return action_measures(joints, spec.person, fps)[static_cast<size_t>(spec.measure)] >= spec.threshold;
}

std::string describe_action_spec(const ActionSpec& spec) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "person " << spec.person + 1 << ": " << action_measure_name(spec.measure) << " >= " << spec.threshold
    << (spec.measure == ActionMeasure::speed ? " m/s" : " m") << " (kind " << spec.kind_rate << ", others "
    << spec.others_rate << "; " << spec.clips << " clips)";
  return o.str();
}

}  // namespace hitmm
