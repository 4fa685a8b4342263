#include "hitmm/eval/physical_metrics.h"

#include <torch/torch.h>

#include <numeric>

#include "hitmm/data/data_stats.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/data/interaction_accuracy.h"

namespace hitmm {

namespace {

double jitter(const at::Tensor& joints, double fps) {
  auto d = joints.diff(1, 1).diff(1, 1).diff(1, 1);  // [2, T-3, 22, 3]
  return d.norm(2, 3).mean().item<double>() * fps * fps * fps;
}

double swapped(const at::Tensor& joints) {
  auto pelvis = joints.select(2, 0);  // [2, T, 3]
  auto flat = [](const at::Tensor& p) { return p.index({torch::indexing::Ellipsis, torch::tensor({0, 2})}); };
  auto p1 = flat(pelvis[0]), p2 = flat(pelvis[1]);  // [T, 2] horizontal
  auto start1 = p1[0], start2 = p2[0];
  auto first_crossed = (p1 - start2).norm(2, 1) < (p1 - start1).norm(2, 1);
  auto second_crossed = (p2 - start1).norm(2, 1) < (p2 - start2).norm(2, 1);
  return (first_crossed & second_crossed).any().item<bool>() ? 1.0 : 0.0;
}

}  // namespace

PhysicalMetrics measure_physics(const at::Tensor& joints, double fps) {
  expect_shape(joints, {2, -1, 22, 3}, "joints");
  if (joints.size(1) < 4) throw InvalidArgument("joints: physical metrics need at least 4 frames");
  expect_finite(joints, "joints");
  if (!(fps > 0)) throw InvalidArgument("fps must be > 0");
  const auto j = joints.to(torch::kFloat);
  const auto clip = measure_clip_physics(j);
  PhysicalMetrics m;
  if (!clip.slide_cm.empty()) {
    m.foot_slide_cm = std::accumulate(clip.slide_cm.begin(), clip.slide_cm.end(), 0.0) /
                      static_cast<double>(clip.slide_cm.size());
  }
  m.penetration_cm = clip.penetration_mean_cm;
  m.interpenetration = trunk_overlap_fraction(j, trunk_contact_m);
  m.jitter = jitter(j, fps);
  m.swapped = swapped(j);
  return m;
}

PhysicalMetrics mean_physics(const std::vector<PhysicalMetrics>& clips) {
  if (clips.empty()) throw InvalidArgument("mean_physics: no clips");
  PhysicalMetrics m;
  for (const auto& c : clips) {
    m.foot_slide_cm += c.foot_slide_cm;
    m.penetration_cm += c.penetration_cm;
    m.interpenetration += c.interpenetration;
    m.jitter += c.jitter;
    m.swapped += c.swapped;
  }
  const double n = static_cast<double>(clips.size());
  for (double* v : {&m.foot_slide_cm, &m.penetration_cm, &m.interpenetration, &m.jitter, &m.swapped}) *v /= n;
  return m;
}

}  // namespace hitmm
