// The Pipeline on a tiny random model: shapes, lengths, determinism, thread safety, progress,
// editing, and every validation error.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "hitmm/core/errors.h"
#include "hitmm/sample/edit_blend.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "tiny_model.h"

namespace hitmm {
namespace {

const Pipeline& tiny() {
  static const Pipeline pipeline = Pipeline::load(test::make_tiny_model("pipeline"));
  return pipeline;
}

GenerateOptions prompt(int64_t frames, uint64_t seed = 1) {
  GenerateOptions o;
  o.text = "one person waves and the other waves back";
  o.frames = frames;
  o.seed = seed;
  o.sampling.iterations = 4;
  return o;
}

template <typename F>
std::string invalid_message(F&& body) {
  try {
    body();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no InvalidArgument)";
}

TEST(Pipeline, GeneratesTheFramesAskedFor) {
  auto r = tiny().generate(prompt(61));
  ASSERT_EQ(r.interactions.size(), 1u);
  const auto& i = r.interactions[0];
  EXPECT_EQ(i.joints.sizes(), (std::vector<int64_t>{2, 61, 22, 3}));
  EXPECT_EQ(i.text, prompt(61).text);
  EXPECT_TRUE(torch::isfinite(i.joints).all().item<bool>());
  GenerateOptions s = prompt(0);
  s.seconds = 1.5;
  EXPECT_EQ(tiny().generate(s).interactions[0].n_frames(), 45);
  auto estimated = tiny().generate(prompt(0)).interactions[0].n_frames();
  EXPECT_GE(estimated, tiny().min_frames());
  EXPECT_LE(estimated, tiny().max_frames());
}

TEST(Pipeline, SameSeedSameInteractionOtherSeedAnother) {
  auto a = tiny().generate(prompt(41, 7)).interactions[0];
  auto b = tiny().generate(prompt(41, 7)).interactions[0];
  auto c = tiny().generate(prompt(41, 8)).interactions[0];
  EXPECT_TRUE(a.joints.equal(b.joints));
  EXPECT_FALSE(a.joints.equal(c.joints));
  auto o = prompt(41, 7);
  o.variations = 3;
  auto many = tiny().generate(o).interactions;
  ASSERT_EQ(many.size(), 3u);
  EXPECT_FALSE(many[0].joints.equal(many[1].joints));
}

TEST(Pipeline, ConcurrentCallsGiveTheSequentialResults) {
  std::vector<torch::Tensor> sequential, concurrent(4);
  for (uint64_t s = 0; s < 4; ++s) sequential.push_back(tiny().generate(prompt(33, s)).interactions[0].joints);
  std::vector<std::thread> threads;
  for (uint64_t s = 0; s < 4; ++s) {
    threads.emplace_back([&, s] { concurrent[s] = tiny().generate(prompt(33, s)).interactions[0].joints; });
  }
  for (auto& t : threads) t.join();
  for (size_t s = 0; s < 4; ++s) EXPECT_TRUE(sequential[s].equal(concurrent[s])) << "seed " << s;
}

TEST(Pipeline, ProgressIsReportedAndCanCancel) {
  std::vector<double> fractions;
  std::vector<std::string> stages;
  tiny().generate(prompt(21), [&](double f, const std::string& s) {
    fractions.push_back(f);
    stages.push_back(s);
    return true;
  });
  ASSERT_GE(fractions.size(), 4u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_NE(std::find(stages.begin(), stages.end(), "tmt"), stages.end());
  // The stages in order, each once or more: what `hitmm bench generate` times.
  std::vector<std::string> order;
  for (const auto& s : stages)
    if (order.empty() || order.back() != s) order.push_back(s);
  EXPECT_EQ(order, (std::vector<std::string>{"text", "tmt", "trt", "decode", "joints", "refine", "done"}));
  EXPECT_THROW(tiny().generate(prompt(21), [](double f, const std::string&) { return f < 0.5; }), Cancelled);
}

TEST(Pipeline, OnlyUnknownWordsWarnButStillGenerate) {
  auto o = prompt(21);
  o.text = "zyxxy qwerty";
  auto r = tiny().generate(o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("vocabulary"), std::string::npos);
  EXPECT_EQ(r.interactions.size(), 1u);
}

TEST(Pipeline, BadInputsNameTheFieldAndTheRange) {
  auto with = [](auto change) {
    auto o = prompt(21);
    change(o);
    return invalid_message([&] { tiny().generate(o); });
  };
  EXPECT_NE(with([](GenerateOptions& o) { o.text = ""; }).find("text"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.text = std::string(600, 'a'); }).find("text"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.text = "bad \xff utf8"; }).find("UTF-8"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.frames = 5; }).find("frames = 5 is outside the allowed range"),
            std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.frames = 100000; }).find("frames"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.seconds = 2.0; }).find("not both"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.variations = 0; }).find("variations = 0"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.variations = 65; }).find("[1, 64]"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.sampling.top_k = 33; }).find("top_k"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.sampling.iterations = 0; }).find("iterations"), std::string::npos);
  EXPECT_NE(with([](GenerateOptions& o) { o.sampling.temperature = -1; }).find("temperature"), std::string::npos);
}

TEST(PipelineEdit, OutsideTheRegionNothingChanges) {
  auto source = tiny().generate(prompt(61, 3)).interactions[0];
  EditOptions o;
  o.text = "two people shake hands";
  o.start = 20;
  o.end = 40;
  o.sampling.iterations = 4;
  auto edited = tiny().edit(source, o).interactions[0];
  ASSERT_EQ(edited.joints.sizes(), source.joints.sizes());
  EXPECT_TRUE(edited.joints.narrow(1, 0, 20).equal(source.joints.narrow(1, 0, 20)));
  EXPECT_TRUE(edited.joints.narrow(1, 40, 21).equal(source.joints.narrow(1, 40, 21)));
  EXPECT_TRUE(edited.rotations.narrow(1, 0, 20).equal(source.rotations.narrow(1, 0, 20)));
  EXPECT_FALSE(edited.joints.narrow(1, 22, 16).equal(source.joints.narrow(1, 22, 16)));
  o.persons = EditPersons::first;
  auto first_only = tiny().edit(source, o).interactions[0];
  EXPECT_TRUE(first_only.joints[1].equal(source.joints[1]));
  EXPECT_FALSE(first_only.joints[0].equal(source.joints[0]));
  auto again = tiny().edit(source, o).interactions[0];
  EXPECT_TRUE(again.joints.equal(first_only.joints));
}

// Person 2 made the active one by the text is edited as the first person of the pair traded
// around (its own canonical frame, first on the timeline), and traded back: exactly that edit.
TEST(PipelineEdit, AnActivePersonTwoIsEditedAsTheFirstOfThePairTradedAround) {
  auto source = tiny().generate(prompt(61, 3)).interactions[0];
  auto traded = source;
  traded.joints = source.joints.flip(0).contiguous();
  traded.rotations = source.rotations.flip(0).contiguous();
  traded.contacts = source.contacts.flip(0).contiguous();
  EditOptions o;
  o.text = "the second person pushes the first";
  o.start = 20;
  o.end = 40;
  o.persons = EditPersons::second;
  o.sampling.iterations = 4;
  const auto edited = tiny().edit(source, o).interactions[0];
  EditOptions as_first = o;
  as_first.text = "the first person pushes the second";
  as_first.persons = EditPersons::first;
  const auto expected = tiny().edit(traded, as_first).interactions[0];
  EXPECT_TRUE(edited.joints.equal(expected.joints.flip(0)));
  EXPECT_TRUE(edited.rotations.equal(expected.rotations.flip(0)));
  EXPECT_TRUE(edited.joints[0].equal(source.joints[0]));  // person 1 kept
  EXPECT_EQ(edited.text, o.text);
}

TEST(PipelineEdit, BadRegionsAndInputsAreRefused) {
  auto source = tiny().generate(prompt(41)).interactions[0];
  auto edit = [&](int64_t start, int64_t end) {
    EditOptions o;
    o.text = "two people shake hands";
    o.start = start;
    o.end = end;
    return invalid_message([&] { tiny().edit(source, o); });
  };
  EXPECT_NE(edit(10, 10).find("0 <= start < end <= 41"), std::string::npos);
  EXPECT_NE(edit(-1, 10).find("region"), std::string::npos);
  EXPECT_NE(edit(30, 50).find("region"), std::string::npos);
  auto broken = source;
  broken.joints = source.joints.clone();
  broken.joints[0][3][4][1] = NAN;
  EditOptions o;
  o.text = "two people shake hands";
  o.start = 0;
  o.end = 10;
  EXPECT_NE(invalid_message([&] { tiny().edit(broken, o); }).find("joints"), std::string::npos);
  EXPECT_THROW(parse_edit_persons("everyone"), InvalidArgument);
}

TEST(EditBlend, ExactOutsideContinuousAtTheBorders) {
  auto source = torch::cumsum(torch::randn({50, 22, 3}) * 0.01, 0);
  auto regenerated = source + torch::tensor({0.5, 0.0, -0.3}).view({1, 1, 3}) + torch::randn({50, 22, 3}) * 0.001;
  auto out = blend_region(source, regenerated, 10, 30, 4);
  EXPECT_TRUE(out.narrow(0, 0, 10).equal(source.narrow(0, 0, 10)));
  EXPECT_TRUE(out.narrow(0, 30, 20).equal(source.narrow(0, 30, 20)));
  // The 0.58 m offset of the regenerated motion is removed at both borders.
  EXPECT_LT((out[10] - source[10]).abs().max().item<double>(), 0.01);
  EXPECT_LT((out[29] - source[29]).abs().max().item<double>(), 0.01);
  EXPECT_THROW(blend_region(source, regenerated, 30, 10, 4), InvalidArgument);
}

TEST(EditBlend, RotationsExactOutsideUnitInsideAndTheNewOnesInTheMiddle) {
  auto unit = [](const torch::Tensor& q) { return q / q.norm(2, -1, true); };
  auto source = unit(torch::randn({40, 22, 4}));
  auto regenerated = unit(torch::randn({40, 22, 4}));
  regenerated.narrow(0, 20, 1).neg_();  // the same rotations as quaternions of the other sign
  auto out = blend_rotations(source, regenerated, 8, 32, 4);
  EXPECT_TRUE(out.narrow(0, 0, 8).equal(source.narrow(0, 0, 8)));
  EXPECT_TRUE(out.narrow(0, 32, 8).equal(source.narrow(0, 32, 8)));
  EXPECT_LT((out.norm(2, -1) - 1).abs().max().item<double>(), 1e-5);
  // Past the crossfade the regenerated rotation itself (either sign), before it a mix.
  auto same = [](const torch::Tensor& a, const torch::Tensor& b) { return (a * b).sum(-1).abs().min().item<double>(); };
  EXPECT_GT(same(out[20], regenerated[20]), 1 - 1e-5);
  EXPECT_GT(same(out[14], regenerated[14]), 1 - 1e-5);
  EXPECT_LT(same(out[8], regenerated[8]), 1 - 1e-3);
  EXPECT_THROW(blend_rotations(source, regenerated, 32, 8, 4), InvalidArgument);
  EXPECT_THROW(blend_rotations(source, regenerated.narrow(0, 0, 30), 8, 12, 4), InvalidArgument);
}

TEST(ModelDir, MissingOrMismatchedStagesAreRefused) {
  namespace fs = std::filesystem;
  EXPECT_THROW(load_model_dir("/nonexistent/model"), IoError);
  const auto dir = test::make_tiny_model("mismatch");
  test::TinySizes other;
  other.codes = 16;
  const auto other_dir = test::make_tiny_model("mismatch_other", other);
  fs::copy_file(fs::path(other_dir) / "tmt.ckpt", fs::path(dir) / "tmt.ckpt", fs::copy_options::overwrite_existing);
  try {
    load_model_dir(dir);
    ADD_FAILURE() << "a TMT of 16 codes with a tokenizer of 32 was accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("TMT codes"), std::string::npos) << e.what();
  }
  std::ofstream(fs::path(dir) / "manifest.json") << R"({"format": "something else"})";
  EXPECT_THROW(load_model_dir(dir), FormatError);
}

}  // namespace
}  // namespace hitmm
