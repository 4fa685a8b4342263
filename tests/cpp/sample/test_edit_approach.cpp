// Edits that walk up first (approach.h, edit_approach.h): where the text's own generation stands
// the persons closer than they stand, a region running to the end begins with a walk and the
// text's motion placed where they stand; one that does not fit says why and is edited as before;
// an active person edited alone acts beside the kept one. Tiny random model, hand-placed persons;
// then the README's case on the bundled model.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/approach.h"
#include "hitmm/sample/pipeline.h"
#include "tiny_model.h"

namespace hitmm {
namespace {

const Pipeline& tiny() {
  static const Pipeline pipeline = Pipeline::load(test::make_tiny_model("approach"));
  return pipeline;
}

double distance(const at::Tensor& joints, int64_t t) {  // pelvis to pelvis on the floor
  const auto d = joints.select(1, t).select(1, pelvis);
  return std::hypot((d[1][0] - d[0][0]).item<double>(), (d[1][2] - d[0][2]).item<double>());
}

// A tiny generation whose persons both stand still (each repeats its first frame), person 2 moved
// so that the pelvises stand `apart` m apart along X.
Interaction standing_apart(double apart, int64_t frames) {
  GenerateOptions g;
  g.text = "two people stand facing each other";
  g.frames = frames;
  g.seed = 2;
  g.sampling.iterations = 2;
  Interaction x = tiny().generate(g).interactions[0];
  for (auto* t : {&x.joints, &x.rotations, &x.contacts}) *t = t->select(1, 0).unsqueeze(1).expand_as(*t).contiguous();
  const auto p = x.joints.select(2, pelvis).select(1, 0);  // [2, 3]
  auto move = torch::zeros({3});
  move[0] = p[0][0].item<double>() + apart - p[1][0].item<double>();
  move[2] = p[0][2].item<double>() - p[1][2].item<double>();
  x.joints[1] += move;
  return x;
}

EditOptions edit_of(const std::string& text, int64_t start, int64_t end, EditPersons persons) {
  EditOptions o;
  o.text = text;
  o.start = start;
  o.end = end;
  o.persons = persons;
  o.seed = 5;
  o.sampling.iterations = 2;
  return o;
}

// The edit's text generated alone for its region, as the edit first does.
Interaction own_generation(const EditOptions& o) {
  GenerateOptions g;
  g.text = o.text;
  g.frames = o.end - o.start;
  g.seed = o.seed;
  g.sampling = o.sampling;
  g.refine = o.refine;
  return tiny().generate(g).interactions[0];
}

double own_start_distance(const EditOptions& o) { return distance(own_generation(o).joints, 0); }

TEST(EditApproach, OneWalkerCoversTheWholeGapFaster) {
  const Pipeline& p = tiny();
  const int64_t ds = p.frames_per_token();
  const double gap = 2.4;
  const auto alone = static_cast<int64_t>(std::ceil(gap / approach_speed_alone_m_s * p.fps()));
  EXPECT_EQ(approach_frames(p, gap, 0.0, 300, false), (alone + ds - 1) / ds * ds);
  EXPECT_EQ(approach_frames(p, approach_margin_m, 0.0, 300, false), 0);
}

// Both persons 4 m farther apart than the text starts them, the region running to the end: they
// walk up (the frames before the region exactly kept) and end the region closer by metres.
TEST(EditApproach, PersonsFarApartWalkUpInARegionThatRunsToTheEnd) {
  const int64_t T = 240;
  EditOptions o = edit_of("two people shake hands", 40, T, EditPersons::both);
  const Interaction source = standing_apart(own_start_distance(o) + 3.0, T);
  const GenerateResult r = tiny().edit(source, o);
  const Interaction& x = r.interactions[0];
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_TRUE(x.joints.narrow(1, 0, 40).equal(source.joints.narrow(1, 0, 40)));
  double closest = 1e9;
  for (int64_t t = 40 + (T - 40) / 2; t < T; ++t) closest = std::min(closest, distance(x.joints, t));
  EXPECT_LT(closest, distance(source.joints, 40) - 2.0);
  EXPECT_TRUE(tiny().edit(source, o).interactions[0].joints.equal(x.joints)) << "the same seed, the same edit";
  o.approach = false;
  EXPECT_FALSE(tiny().edit(source, o).interactions[0].joints.equal(x.joints));
}

// A region ending before the interaction does cannot walk back: the edit is made where the persons
// stand, exactly as without the approach, with a warning that says why.
TEST(EditApproach, AWalkThatCannotBeUndoneBeforeKeptFramesIsAWarning) {
  const int64_t T = 240;
  EditOptions o = edit_of("two people shake hands", 40, 150, EditPersons::both);
  const Interaction source = standing_apart(own_start_distance(o) + 3.0, T);
  const GenerateResult r = tiny().edit(source, o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("walking up is made only"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("frame 40"), std::string::npos) << r.warnings[0];
  o.approach = false;
  const GenerateResult plain = tiny().edit(source, o);
  EXPECT_TRUE(plain.warnings.empty());
  EXPECT_TRUE(plain.interactions[0].joints.equal(r.interactions[0].joints));
}

// A walk longer than half the region is a warning too, naming where a region that fits would start.
TEST(EditApproach, AWalkLongerThanHalfTheRegionIsAWarning) {
  const int64_t T = 240;
  EditOptions o = edit_of("two people shake hands", 180, T, EditPersons::both);
  const Interaction source = standing_apart(own_start_distance(o) + 3.0, T);
  const GenerateResult r = tiny().edit(source, o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("of the region's 60 frames, more than it can spare"), std::string::npos) << r.warnings[0];
  // Twice the walk (it may take half the region) before the end.
  const auto walk = approach_frames(tiny(), distance(source.joints, 180) - own_start_distance(o), 0.0, 1 << 20);
  EXPECT_NE(r.warnings[0].find("start it by frame " + std::to_string(T - 2 * walk)), std::string::npos) << r.warnings[0];
  EXPECT_TRUE(r.interactions[0].joints.narrow(1, 0, 180).equal(source.joints.narrow(1, 0, 180)));
}

// The active person edited alone over the whole take: its text's own generation, placed so that at
// its closest frame it stands beside the kept person as far as the generation has it; the kept
// person exactly as given.
TEST(EditApproach, AnActivePersonAloneActsBesideTheKeptOne) {
  const int64_t T = 120;
  EditOptions o = edit_of("the first person pushes the second", 0, T, EditPersons::first);
  o.refine = false;
  const Interaction source = standing_apart(4.0, T);
  const Interaction x = tiny().edit(source, o).interactions[0];
  EXPECT_TRUE(x.joints[1].equal(source.joints[1]));
  const Interaction own = own_generation(o);
  int64_t anchor = 0;
  for (int64_t t = 1; t < T; ++t) {
    if (distance(own.joints, t) < distance(own.joints, anchor)) anchor = t;
  }
  EXPECT_NEAR(distance(x.joints, anchor), distance(own.joints, anchor), 1e-3);
  // Moved as a whole: the body's own shape is the generation's on every frame.
  auto shape = [](const at::Tensor& j) { return j - j.select(1, pelvis).unsqueeze(1); };  // [T, 22, 3]
  const auto a = shape(x.joints[0]).norm(2, -1), b = shape(own.joints[0]).norm(2, -1);
  EXPECT_LT((a - b).abs().max().item<double>(), 1e-4);
}

// The README's case on the bundled model: after a wave the persons stand about 3 m apart; a push
// over frames 30 to the end, both persons, walks them up and person 2's hands reach person 1's
// chest (before: they pushed the air 2.9 m away). Person 2 alone from frame 0 acts beside person 1;
// person 2 alone over 30-70 cannot walk 3 m and back: a warning.
TEST(EditApproach, TheReadmePushReachesTheChest) {
  const Pipeline bundled = Pipeline::load();
  GenerateOptions g;
  g.text = "one person waves, the other waves back";
  const Interaction wave = bundled.generate(g).interactions[0];
  const int64_t T = wave.n_frames();
  ASSERT_GT(distance(wave.joints, 30), 2.5) << "the wave no longer leaves the persons apart: the case is not tested";
  auto hands_to_chest = [&](const Interaction& x, int64_t from) {  // person 2's wrists to person 1's spine3
    double best = 1e9;
    for (int w : {l_wrist, r_wrist}) {
      const auto d = (x.joints[1].select(1, w) - x.joints[0].select(1, spine3)).slice(0, from).norm(2, -1);
      best = std::min(best, d.min().item<double>());
    }
    return best;
  };
  EditOptions o;
  o.text = "the second person pushes the first";
  o.start = 30;
  o.end = T;
  EXPECT_LT(hands_to_chest(bundled.edit(wave, o).interactions[0], 30), 0.25);
  o.persons = EditPersons::second;
  o.start = 0;
  const Interaction alone = bundled.edit(wave, o).interactions[0];
  EXPECT_LT(hands_to_chest(alone, 0), 0.25);
  EXPECT_TRUE(alone.joints[0].equal(wave.joints[0]));
  o.start = 30;
  o.end = 70;
  const GenerateResult refused = bundled.edit(wave, o);
  ASSERT_EQ(refused.warnings.size(), 1u);
  EXPECT_NE(refused.warnings[0].find("walking up"), std::string::npos) << refused.warnings[0];
}

}  // namespace
}  // namespace hitmm
