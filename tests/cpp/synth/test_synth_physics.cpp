// Physical plausibility of every kind: planted feet, no ground penetration, bodies apart, hands
// that meet, and a passive person who reacts after the active one.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <algorithm>
#include <numeric>

#include "hitmm/data/data_stats.h"
#include "hitmm/data/synth.h"
#include "hitmm/motion/skeleton.h"
#include "synth_test_support.h"

namespace hitmm {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

TEST(SynthPhysics, FeetDoNotSlideInContactForEveryKind) {
  for (const auto& [kind, clips] : test::synth_samples()) {
    std::vector<double> slide;
    for (const SynthClip& c : clips) {
      const ClipPhysics p = measure_clip_physics(c.interaction.joints);
      slide.insert(slide.end(), p.slide_cm.begin(), p.slide_cm.end());
    }
    ASSERT_FALSE(slide.empty()) << kind;
    const double mean = std::accumulate(slide.begin(), slide.end(), 0.0) / slide.size();
    EXPECT_LE(mean, 1.0) << kind;
    EXPECT_LE(percentile(slide, 0.95), 1.0) << kind;
  }
}

TEST(SynthPhysics, NoGroundPenetrationForEveryKind) {
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const SynthClip& c : clips) {
      const ClipPhysics p = measure_clip_physics(c.interaction.joints);
      EXPECT_LE(p.penetration_max_cm, 1.0) << kind;
      // Standing on the floor: the lowest joint comes within a few centimetres of it.
      const double low = c.interaction.joints.select(-1, 1).min().item<double>();
      EXPECT_LT(low, 0.05) << kind;
    }
  }
}

TEST(SynthPhysics, BodiesNeverInterpenetrate) {
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const SynthClip& c : clips) {
      const ClipPhysics p = measure_clip_physics(c.interaction.joints);
      EXPECT_GT(p.min_pelvis_distance_m, 0.25) << kind;
      EXPECT_GT(p.min_trunk_distance_m, 0.18) << kind;
    }
  }
}

TEST(SynthContact, HandshakeRightHandsMeetAtContact) {
  for (int i = 0; i < 12; ++i) {
    const SynthClip c = synth_clip("handshake", 3, i);
    ASSERT_EQ(c.contacts.size(), 1u);
    const SynthContact& k = c.contacts.front();
    EXPECT_EQ(k.joint_a, r_wrist);
    EXPECT_EQ(k.joint_b, r_wrist);
    EXPECT_GE(k.last - k.first, 20);
    const auto d = joint_distances_cm(c.interaction.joints, k.joint_a, k.joint_b, k.first, k.last);
    EXPECT_LE(*std::max_element(d.begin(), d.end()), 6.0) << "clip " << i;
    // Before the hands are offered they are well apart.
    const auto start = joint_distances_cm(c.interaction.joints, r_wrist, r_wrist, 0, 0);
    EXPECT_GT(start.front(), 20.0);
  }
}

TEST(SynthContact, HandContactsOfOtherKindsMeet) {
  for (const char* kind : {"high_five", "fist_bump", "give", "pull", "dance"}) {
    for (const SynthClip& c : test::synth_samples().at(kind)) {
      ASSERT_FALSE(c.contacts.empty()) << kind;
      for (const SynthContact& k : c.contacts) {
        const auto d = joint_distances_cm(c.interaction.joints, k.joint_a, k.joint_b, k.first, k.last);
        EXPECT_LE(*std::max_element(d.begin(), d.end()), 8.0) << kind;
      }
    }
  }
}

// First frame at which a person's smoothed joint speed passes a quarter of its peak.
int64_t motion_onset(const at::Tensor& person) {
  const at::Tensor p = person.to(at::kDouble);                                       // [T, 22, 3]
  at::Tensor e = (p.slice(0, 1) - p.slice(0, 0, -1)).norm(2, {-1}).sum(-1);          // [T-1]
  e = at::avg_pool1d(e.view({1, 1, -1}), {5}, {1}, {2}, false, false).view({-1});    // [T-1]
  const double peak = e.max().item<double>();
  auto acc = e.accessor<double, 1>();
  for (int64_t t = 0; t < e.size(0); ++t) {
    if (acc[t] > 0.25 * peak) return t;
  }
  return e.size(0);
}

TEST(SynthTiming, PassiveReactsAfterActive) {
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (size_t i = 0; i < clips.size(); ++i) {
      const at::Tensor& j = clips[i].interaction.joints;
      const int64_t a = motion_onset(j[0]), b = motion_onset(j[1]);
      EXPECT_LT(a, b) << kind << " clip " << i;
    }
  }
}

}  // namespace
}  // namespace hitmm
