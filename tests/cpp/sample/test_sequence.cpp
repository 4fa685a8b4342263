// Long interactions from a sequence of prompts, on a tiny random model: lengths beyond one
// generation, segment borders, the context kept, one world frame, determinism, persons, progress,
// and every bad input named by segment and field.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hitmm/core/errors.h"
#include "hitmm/sample/sequence.h"
#include "tiny_model.h"

namespace hitmm {
namespace {

const Pipeline& tiny() {
  static const Pipeline pipeline = Pipeline::load(test::make_tiny_model("sequence"));
  return pipeline;
}

SequenceOptions three(double a = 2.0, double b = 3.0, double c = 2.0) {
  SequenceOptions o;
  o.segments = {{"two people shake hands", a}, {"they walk side by side", b}, {"they wave goodbye", c}};
  o.seed = 4;
  o.sampling.iterations = 2;
  return o;
}

template <typename F>
std::string invalid_message(F&& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Sequence, SegmentsFollowOneAnotherOnOneTimeline) {
  const auto r = generate_sequence(tiny(), three());
  ASSERT_EQ(r.interactions.size(), 1u);
  const Interaction& x = r.interactions[0];
  EXPECT_EQ(x.n_frames(), 60 + 90 + 60);
  ASSERT_EQ(x.segments.size(), 3u);
  EXPECT_EQ(x.segments[0].first, 0);
  EXPECT_EQ(x.segments[0].end, 60);
  EXPECT_EQ(x.segments[1].first, 60);
  EXPECT_EQ(x.segments[1].end, 150);
  EXPECT_EQ(x.segments[2].end, 210);
  EXPECT_EQ(x.segments[1].text, "they walk side by side");
  EXPECT_TRUE(torch::isfinite(x.joints).all().item<bool>());
  // The first segment is the generation of its text; what follows only adds frames after it.
  GenerateOptions g;
  g.text = "two people shake hands";
  g.frames = 60;
  g.seed = 4;
  g.sampling.iterations = 2;
  EXPECT_TRUE(x.joints.slice(1, 0, 60).equal(tiny().generate(g).interactions[0].joints));
  EXPECT_TRUE(generate_sequence(tiny(), three()).interactions[0].joints.equal(x.joints));
}

TEST(Sequence, AFirstSegmentShorterThanTheContextIsContinued) {
  // Half a second first (fewer frames than the one-second context), then two seconds.
  const auto r = generate_sequence(tiny(), three(0.5, 2.0, 1.0));
  const Interaction& x = r.interactions[0];
  EXPECT_EQ(x.n_frames(), 15 + 60 + 30);
  ASSERT_EQ(x.segments.size(), 3u);
  EXPECT_EQ(x.segments[1].first, 15);
  EXPECT_EQ(x.segments[2].end, 105);
  EXPECT_TRUE(torch::isfinite(x.joints).all().item<bool>());
}

TEST(Sequence, LongerThanOneGenerationIsMadeWindowByWindow) {
  SequenceOptions o = three(0, 0, 0);
  const double longest = tiny().max_frames() / tiny().fps();
  o.segments = {{"two people walk side by side", 2.5 * longest}, {"they stop and wave", 1.0}};
  const Interaction x = generate_sequence(tiny(), o).interactions[0];
  const int64_t want = std::llround(2.5 * longest * tiny().fps()) + 30;
  EXPECT_EQ(x.n_frames(), want);
  // The first window is a generation of the model's longest length; later windows only add frames.
  GenerateOptions g;
  g.text = o.segments[0].text;
  g.frames = tiny().max_frames();
  g.seed = o.seed;
  g.sampling = o.sampling;
  EXPECT_TRUE(x.joints.slice(1, 0, g.frames).equal(tiny().generate(g).interactions[0].joints));
  ASSERT_EQ(x.segments.size(), 2u);
  EXPECT_EQ(x.segments[0].end, want - 30);
}

// A take longer than one generation is edited as a short one: the region regenerated, the rest kept.
TEST(Sequence, ALongTakeIsEditedThroughTheWindowAroundTheRegion) {
  SequenceOptions o = three();
  const double longest = tiny().max_frames() / tiny().fps();
  o.segments = {{"two people walk side by side", longest}, {"they wave", longest}};
  const Interaction x = generate_sequence(tiny(), o).interactions[0];
  ASSERT_GT(x.n_frames(), tiny().max_frames());
  EditOptions e;
  e.text = "two people hug";
  e.start = x.n_frames() - 200;
  e.end = x.n_frames() - 140;
  e.sampling.iterations = 2;
  const Interaction y = tiny().edit(x, e).interactions[0];
  ASSERT_EQ(y.n_frames(), x.n_frames());
  EXPECT_TRUE(y.joints.slice(1, 0, e.start).equal(x.joints.slice(1, 0, e.start)));
  EXPECT_TRUE(y.joints.slice(1, e.end).equal(x.joints.slice(1, e.end)));
  EXPECT_FALSE(y.joints.slice(1, e.start, e.end).equal(x.joints.slice(1, e.start, e.end)));
  EXPECT_EQ(y.segments.size(), 2u);
  e.start = 0;
  e.end = x.n_frames();
  EXPECT_NE(invalid_message([&] { tiny().edit(x, e); }).find("at most"), std::string::npos);
}

TEST(Sequence, ApproachFramesCoverHalfTheGapInWholeTokens) {
  const Pipeline& p = tiny();
  const int64_t ds = p.frames_per_token();
  EXPECT_EQ(approach_frames(p, approach_margin_m, 0.0, 150), 0) << "within the margin: no approach";
  EXPECT_EQ(approach_frames(p, -2.0, approach_turn_rad, 150), 0);
  const double gap = 1.6;
  const auto walk = static_cast<int64_t>(std::ceil(0.5 * gap / approach_speed_m_s * p.fps()));
  const int64_t want = (walk + ds - 1) / ds * ds;
  EXPECT_EQ(approach_frames(p, gap, 0.0, 150), want);
  const auto turn = (static_cast<int64_t>(std::ceil(approach_turn_seconds * p.fps())) + ds - 1) / ds * ds;
  EXPECT_EQ(approach_frames(p, gap, -3.0, 150), std::max(want, turn));
  EXPECT_EQ(approach_frames(p, 0.0, 2.0, 150), turn) << "a person facing otherwise turns first";
  EXPECT_EQ(approach_frames(p, 20.0, 0.0, 150), (150 - p.min_frames()) / ds * ds) << "the text keeps its shortest length";
  EXPECT_EQ(approach_frames(p, 20.0, 0.0, p.min_frames() + ds - 1), 0) << "no whole token to spare";
}

// With the bundled model a wave leaves the persons about 3 m apart, and a handshake's own
// generation starts them within about 1 m: the handshake segment begins with an approach that
// brings them to that distance, after which the handshake is that generation, placed (before,
// the hands stayed 2 m apart).
TEST(Sequence, PersonsFarApartComeCloserBeforeTheNextText) {
  const Pipeline bundled = Pipeline::load();
  SequenceOptions o;
  o.segments = {{"one person waves, the other waves back", 5.0}, {"two people shake hands", 5.0}};
  const Interaction x = generate_sequence(bundled, o).interactions[0];
  ASSERT_EQ(x.n_frames(), 300);
  auto distance = [](const at::Tensor& j, int64_t t) {  // pelvis to pelvis on the floor
    auto d = j.select(1, t).select(1, 0);
    return std::hypot((d[1][0] - d[0][0]).item<double>(), (d[1][2] - d[0][2]).item<double>());
  };
  GenerateOptions g;
  g.text = o.segments[1].text;
  g.frames = 150;
  g.seed = o.seed + 1;
  const double gap = distance(x.joints, 149) - distance(bundled.generate(g).interactions[0].joints, 0);
  ASSERT_GT(gap, 1.0) << "the wave no longer leaves the persons apart: the case is not tested";
  const int64_t approach = approach_frames(bundled, gap, 0.0, 150);
  ASSERT_GT(approach, 0);
  g.frames = 150 - approach;  // the generation placed after the approach
  const Interaction own = bundled.generate(g).interactions[0];
  const int64_t met = 150 + approach;  // its first frame
  for (int64_t t = 0; t < own.n_frames(); t += 10) {  // placed rigidly: the same distances
    EXPECT_NEAR(distance(x.joints, met + t), distance(own.joints, t), 1e-3) << "frame " << met + t;
  }
  EXPECT_LT(distance(x.joints, met), distance(x.joints, 149) - 1.0);
  // The hands come as close as the text's own generation brings them (a handshake: they meet),
  // where before the approach they stayed metres apart.
  auto closest_hands = [](const at::Tensor& j) {  // [2, T, 22, 3] -> metres, any pair of wrists
    double best = 1e9;
    for (int a : {20, 21}) {
      for (int b : {20, 21}) best = std::min(best, (j[0].select(1, a) - j[1].select(1, b)).norm(2, -1).min().item<double>());
    }
    return best;
  };
  EXPECT_NEAR(closest_hands(x.joints.slice(1, met)), closest_hands(own.joints), 1e-3);
  EXPECT_LT(closest_hands(x.joints.slice(1, met)), closest_hands(x.joints.slice(1, 0, 150)) - 1.0);
  EXPECT_EQ(x.segments.at(1).first, 150);
  EXPECT_TRUE(generate_sequence(bundled, o).interactions[0].joints.equal(x.joints));
}

TEST(Sequence, OnePersonActsWhileTheOtherGoesOn) {
  SequenceOptions o = three();
  o.segments[1].persons = EditPersons::second;
  const Interaction x = generate_sequence(tiny(), o).interactions[0];
  EXPECT_EQ(x.segments[1].persons, "second");
  EXPECT_EQ(x.n_frames(), 210);
  EXPECT_FALSE(x.joints.equal(generate_sequence(tiny(), three()).interactions[0].joints));
}

TEST(Sequence, ProgressRunsOverTheWholeSequenceAndCanCancel) {
  std::vector<double> seen;
  generate_sequence(tiny(), three(), [&](double f, const std::string&) {
    seen.push_back(f);
    return true;
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  int calls = 0;
  EXPECT_THROW(generate_sequence(tiny(), three(), [&](double, const std::string&) { return ++calls < 5; }),
               Cancelled);
}

TEST(Sequence, BadSegmentsAreNamed) {
  SequenceOptions o = three();
  o.segments[1].text = "  ";
  auto msg = invalid_message([&] { generate_sequence(tiny(), o); });
  EXPECT_NE(msg.find("segment 2: text is empty"), std::string::npos) << msg;
  o = three(2.0, 0.1);
  msg = invalid_message([&] { generate_sequence(tiny(), o); });
  EXPECT_NE(msg.find("segment 2: seconds"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fewer than the model's"), std::string::npos) << msg;
  o = three();
  o.segments.assign(max_sequence_segments + 1, o.segments[0]);
  msg = invalid_message([&] { generate_sequence(tiny(), o); });
  EXPECT_NE(msg.find("65 segments"), std::string::npos) << msg;
  o = three();
  o.segments[0].persons = EditPersons::first;
  msg = invalid_message([&] { generate_sequence(tiny(), o); });
  EXPECT_NE(msg.find("segment 1: persons"), std::string::npos) << msg;
  o = three(2.0, -1.0);
  msg = invalid_message([&] { generate_sequence(tiny(), o); });
  EXPECT_NE(msg.find("segment 2: seconds"), std::string::npos) << msg;
}

TEST(Sequence, TimelineFilesAreReadAndBadOnesNamed) {
  const auto dir = std::filesystem::temp_directory_path() / ("hitmm_timeline_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  const auto good = read_timeline(write("good.json", R"([{"text": "they hug", "seconds": 3},
      {"text": "the second person waves", "persons": "second"}])"));
  ASSERT_EQ(good.size(), 2u);
  EXPECT_DOUBLE_EQ(good[0].seconds, 3.0);
  EXPECT_EQ(good[1].persons, EditPersons::second);
  EXPECT_DOUBLE_EQ(good[1].seconds, 0.0);
  auto msg = invalid_message([&] { read_timeline(write("a.json", R"({"text": "x"})")); });
  EXPECT_NE(msg.find("non-empty array"), std::string::npos) << msg;
  msg = invalid_message([&] { read_timeline(write("b.json", R"([{"text": "x"}, {"seconds": 2}])")); });
  EXPECT_NE(msg.find("segment 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("text"), std::string::npos) << msg;
  msg = invalid_message([&] { read_timeline(write("c.json", R"([{"text": "x", "secs": 2}])")); });
  EXPECT_NE(msg.find("secs"), std::string::npos) << msg;
  msg = invalid_message([&] { read_timeline(write("d.json", R"([{"text": "x", "seconds": "two"}])")); });
  EXPECT_NE(msg.find("seconds"), std::string::npos) << msg;
  msg = invalid_message([&] { read_timeline(write("e.json", R"([{"text": "x", "persons": "third"}])")); });
  EXPECT_NE(msg.find("persons"), std::string::npos) << msg;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hitmm
