#include "hitmm/data/interaction_accuracy.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <sstream>

#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/parallel.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

at::Tensor checked_joints(const at::Tensor& joints, const char* name) {
  expect_shape(joints, {2, -1, n_joints, 3}, name);
  if (joints.size(1) < 1) throw InvalidArgument(std::string(name) + " must hold at least 1 frame");
  expect_finite(joints, name);
  return joints.to(at::kDouble).contiguous();
}

// series [..., T] -> [..., frames], linear between neighbouring frames.
at::Tensor resample(const at::Tensor& series, int64_t frames) {
  const int64_t T = series.size(-1);
  if (T == frames) return series;
  const auto at_ = at::linspace(0.0, static_cast<double>(T - 1), frames, series.options());  // [frames]
  const auto lo = at_.floor().to(at::kLong).clamp_max(T - 1), hi = (lo + 1).clamp_max(T - 1);
  const auto w = at_ - lo.to(at::kDouble);
  return series.index_select(-1, lo) * (1 - w) + series.index_select(-1, hi) * w;
}

std::vector<double> values_of(const at::Tensor& t) {
  const auto c = t.to(at::kDouble).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

// One pattern's figures on one motion.
struct PatternMeasure {
  bool happened = true;
  double best_m = 0;
  int64_t onset = -1;
};

PatternMeasure measure_pattern(const at::Tensor& j, const KindContactSpec& spec, const ContactPattern& pattern) {
  PatternMeasure m;
  at::Tensor worst, any_touch;  // [T]
  for (int index : pattern.pairs) {
    const PairSpec& p = spec.pairs.at(index);
    const auto a = j[0].select(1, p.joint_a), b = j[1].select(1, p.joint_b);  // [T, 3]
    const auto distance = at::linalg_vector_norm(a - b, 2, {-1});              // [T]
    const auto height = (a.select(1, 1) + b.select(1, 1)) * 0.5;
    const auto touch = (distance <= p.touch_m) & (height >= p.height_lo_m) & (height <= p.height_hi_m);
    m.happened = m.happened && touch.sum().item<int64_t>() >= p.min_frames;
    worst = worst.defined() ? at::maximum(worst, distance) : distance;
    any_touch = any_touch.defined() ? (any_touch | touch) : touch;
  }
  m.best_m = worst.min().item<double>();
  const auto touching = any_touch.nonzero();
  if (touching.size(0) > 0) m.onset = touching[0][0].item<int64_t>();
  return m;
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at_ = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at_)), hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (at_ - static_cast<double>(lo));
}

double trunk_overlap_fraction(const at::Tensor& joints, double closer_than_m) {
  const auto j = checked_joints(joints, "joints");
  const auto index = at::tensor(std::vector<int64_t>{pelvis, spine1, spine2, spine3, neck, head});
  const auto a = j[0].index_select(1, index), b = j[1].index_select(1, index);  // [T, 6, 3]
  const auto closest = at::cdist(a, b).flatten(1).amin(1);                       // [T]
  return (closest < closer_than_m).to(at::kDouble).mean().item<double>();
}

at::Tensor pelvis_distances(const at::Tensor& joints) {
  const auto j = checked_joints(joints, "joints");
  return at::linalg_vector_norm(j[0].select(1, pelvis) - j[1].select(1, pelvis), 2, {-1});  // [T]
}

ClosestHands closest_hands(const at::Tensor& joints) {
  const auto j = checked_joints(joints, "joints");
  ClosestHands best;
  best.distance_m = -1;
  for (int a : {l_wrist, r_wrist}) {
    for (int b : {l_wrist, r_wrist}) {
      const auto d = at::linalg_vector_norm(j[0].select(1, a) - j[1].select(1, b), 2, {-1});  // [T]
      const int64_t frame = d.argmin().item<int64_t>();
      const double value = d[frame].item<double>();
      if (best.distance_m < 0 || value < best.distance_m) best = {value, frame, a, b};
    }
  }
  return best;
}

at::Tensor facing_angles_deg(const at::Tensor& joints) {
  const auto j = checked_joints(joints, "joints");
  const auto across = j.select(2, r_hip) - j.select(2, l_hip) + j.select(2, r_shoulder) - j.select(2, l_shoulder);
  // forward = up x across = (across_z, 0, -across_x): [2, T] each
  const auto fx = across.select(2, 2), fz = -across.select(2, 0);
  const auto root = j.select(2, pelvis);                  // [2, T, 3]
  const auto to_other = root.flip({0}) - root;            // [2, T, 3]
  const auto dx = to_other.select(2, 0), dz = to_other.select(2, 2);
  return at::atan2((fx * dz - fz * dx).abs(), fx * dx + fz * dz) * kDegrees;  // [2, T]
}

ContactMeasure measure_contact(const at::Tensor& joints, const KindContactSpec& spec) {
  const auto j = checked_joints(joints, "joints");
  if (spec.patterns.empty()) throw InvalidArgument("contact spec of kind '" + spec.kind + "' has no patterns");
  ContactMeasure out;
  out.frames = j.size(1);
  bool chosen = false;
  for (const auto& pattern : spec.patterns) {
    const PatternMeasure m = measure_pattern(j, spec, pattern);
    // The first pattern that happened stands; until one does, the closest.
    const bool better = !chosen || (m.happened && !out.happened) || (!out.happened && !m.happened && m.best_m < out.best_m);
    if (!better) continue;
    out.happened = m.happened;
    out.best_m = m.best_m;
    out.onset = m.onset;
    chosen = true;
  }
  return out;
}

ClipAccuracy grade_interaction(const at::Tensor& motion, const at::Tensor& reference, const std::string& kind,
                               const KindContactSpec* spec) {
  const auto m = checked_joints(motion, "motion"), r = checked_joints(reference, "reference");
  const int64_t T = r.size(1);
  ClipAccuracy out;
  out.kind = kind;
  if (spec) {
    out.contact_kind = true;
    out.contact = measure_contact(m, *spec);
    out.reference_contact = measure_contact(r, *spec);
  }
  const auto distance = pelvis_distances(m);  // [Tm]
  out.pelvis_error_m = (resample(distance, T) - pelvis_distances(r)).abs().mean().item<double>();
  out.facing_error_deg = (resample(facing_angles_deg(m), T) - facing_angles_deg(r)).abs().mean().item<double>();
  out.interpenetration = trunk_overlap_fraction(m);
  out.pelvis_distance_m = quantile(values_of(distance), 0.5);
  return out;
}

std::vector<KindAccuracy> summarize_accuracy(const std::vector<ClipAccuracy>& clips) {
  std::map<std::string, std::vector<const ClipAccuracy*>> by_kind;
  for (const auto& c : clips) by_kind[c.kind].push_back(&c);
  std::vector<KindAccuracy> out;
  for (const auto& [kind, members] : by_kind) {
    KindAccuracy k;
    k.kind = kind;
    k.clips = static_cast<int64_t>(members.size());
    std::vector<double> best, onset, pelvis, facing, distance;
    double happened = 0, overlap = 0;
    for (const ClipAccuracy* c : members) {
      pelvis.push_back(100 * c->pelvis_error_m);
      facing.push_back(c->facing_error_deg);
      distance.push_back(c->pelvis_distance_m);
      overlap += c->interpenetration;
      if (!c->contact_kind) continue;
      k.contact_kind = true;
      happened += c->contact.happened ? 1 : 0;
      best.push_back(100 * c->contact.best_m);
      if (c->contact.onset >= 0 && c->reference_contact.onset >= 0) {
        onset.push_back(std::abs(static_cast<double>(c->contact.onset) / c->contact.frames -
                                 static_cast<double>(c->reference_contact.onset) / c->reference_contact.frames));
      }
    }
    if (!best.empty()) k.contact_rate = happened / static_cast<double>(best.size());
    k.best_median_cm = quantile(best, 0.5);
    k.best_p90_cm = quantile(best, 0.9);
    k.onset_error = quantile(onset, 0.5);
    k.onset_clips = static_cast<int64_t>(onset.size());
    k.pelvis_error_cm = quantile(pelvis, 0.5);
    k.facing_error_deg = quantile(facing, 0.5);
    k.interpenetration = overlap / static_cast<double>(members.size());
    k.pelvis_distance_m = quantile(distance, 0.5);
    out.push_back(k);
  }
  return out;
}

std::vector<KindAccuracy> ground_truth_accuracy(const std::string& root,
                                                const std::map<std::string, KindContactSpec>& specs, int threads,
                                                const std::vector<std::string>& left_out) {
  if (threads < 1 || threads > 64) {
    throw InvalidArgument("threads=" + std::to_string(threads) + " is not allowed: it must be in [1, 64]");
  }
  const DataKinds kinds = read_data_kinds(root);
  std::vector<std::string> ids;
  for (const auto& [id, kind] : kinds.kind_of) ids.push_back(id);
  if (ids.empty()) {
    for (const char* split : {"train", "val", "test"}) {
      if (!std::filesystem::exists(std::filesystem::path(root) / (std::string(split) + ".txt"))) continue;
      for (const auto& id : read_split(root, split)) ids.push_back(id);
    }
  }
  ids.erase(std::remove_if(ids.begin(), ids.end(),
                           [&](const std::string& id) {
                             return std::find(left_out.begin(), left_out.end(), id) != left_out.end();
                           }),
            ids.end());
  std::vector<ClipAccuracy> graded(ids.size());
  parallel_for(ids.size(), threads, [&](int, size_t i) {
    const std::string kind = kinds.kind(ids[i]);
    const auto spec = specs.find(kind);
    const auto joints = read_interhuman_joints(root, ids[i]);
    graded[i] = grade_interaction(joints, joints, kind, spec == specs.end() ? nullptr : &spec->second);
  });
  return summarize_accuracy(graded);
}

std::string format_accuracy(const std::vector<KindAccuracy>& rows) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o << "| kind | clips | contact rate | best-frame distance median / p90 (cm) | pelvis distance median (m) | "
       "interpenetration |\n|---|---|---|---|---|---|\n";
  for (const auto& k : rows) {
    o.precision(2);
    o << "| " << k.kind << " | " << k.clips << " | ";
    if (k.contact_kind) {
      o << k.contact_rate << " | ";
      o.precision(1);
      o << k.best_median_cm << " / " << k.best_p90_cm << " | ";
    } else {
      o << "- | - | ";
    }
    o.precision(2);
    o << k.pelvis_distance_m << " | ";
    o.precision(3);
    o << k.interpenetration << " |\n";
  }
  return o.str();
}

}  // namespace hitmm
