// `hitmm eval` end to end on a tiny random model and a small procedural test split: the Table-II
// rows with confidence intervals (ground truth first), the physical metrics, the editing table,
// determinism, and the refusals of bad options.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <filesystem>

#include "eval_test_support.h"
#include "hitmm/eval/evaluation.h"
#include "hitmm/eval/evaluator_trainer.h"
#include "hitmm/core/errors.h"
#include "../data/accuracy_test_support.h"
#include "../sample/tiny_model.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

EvaluationOptions small_evaluation() {
  static const std::string model = test::make_tiny_model("eval");
  static const std::string evaluator = [] {
    EvaluatorTrainOptions t;
    t.data = {test::eval_dataset()};
    t.out = (fs::path(model) / "evaluator.ckpt").string();
    t.config = test::tiny_evaluator_config();
    t.steps = 5;
    t.batch_size = 8;
    t.max_frames = 120;
    t.quiet = true;
    train_evaluator(t);
    return t.out;
  }();
  EvaluationOptions o;
  o.model_dir = model;
  o.data = {test::eval_dataset()};
  o.max_frames = 120;
  o.batch_size = 4;
  o.repetitions = 2;
  o.mm_texts = 2;
  o.mm_generations = 3;
  o.edit_clips = 3;
  o.edit_repetitions = 1;
  o.edit_accuracy_clips = 3;
  o.sequence_clips = 3;
  o.sampling.iterations = 2;
  return o;
}

TEST(Evaluation, ReportsGroundTruthAndModelRowsWithIntervals) {
  const auto report = evaluate(small_evaluation());
  ASSERT_EQ(report.rows.size(), 5u);
  EXPECT_EQ(report.rows[0].name, "Ground Truth");
  EXPECT_EQ(report.rows[1].name, "Tokenizer reconstruction");
  EXPECT_EQ(report.rows[2].name, "Reconstruction, estimated placement");
  EXPECT_EQ(report.rows[3].name, "Data's base layer, TRT's residual layers");
  EXPECT_EQ(report.rows[4].name, "hitmm");
  EXPECT_EQ(report.repetitions, 2);
  EXPECT_EQ(report.clips, 6);
  for (const auto& row : report.rows) {
    for (const auto* v : {&row.top1, &row.top2, &row.top3}) {
      EXPECT_GE(v->mean, 0.0);
      EXPECT_LE(v->mean, 1.0);
    }
    EXPECT_LE(row.top1.mean, row.top2.mean);
    EXPECT_LE(row.top2.mean, row.top3.mean);
    EXPECT_GT(row.diversity.mean, 0.0);
    EXPECT_GE(row.fid.mean, 0.0);
  }
  // A random model's motions are farther from the test set than a resample of the test set is.
  EXPECT_GT(report.rows[4].fid.mean, report.rows[0].fid.mean);
  EXPECT_TRUE(report.rows[4].has_mmodality);
  EXPECT_FALSE(report.rows[0].has_mmodality);
  EXPECT_FALSE(report.rows[1].has_mmodality);
  EXPECT_FALSE(report.rows[2].has_mmodality);
  EXPECT_FALSE(report.rows[3].has_mmodality);
  // The (random) placement estimator puts person 2 elsewhere than the data, and the (random) TRT's
  // residual codes are not the data's: both ablations grade other motions than the reconstruction.
  EXPECT_NE(report.rows[2].mm_dist.mean, report.rows[1].mm_dist.mean);
  EXPECT_NE(report.rows[3].mm_dist.mean, report.rows[1].mm_dist.mean);
  ASSERT_EQ(report.edits.size(), 3u);
  EXPECT_EQ(report.edits[0].task, "prefix");
  EXPECT_EQ(report.edits[1].task, "in-between");
  EXPECT_EQ(report.edits[2].task, "suffix");
  for (const auto& e : report.edits) EXPECT_GT(e.seam_jerk_ratio.mean, 0.0);

  const auto md = report.to_markdown();
  EXPECT_NE(md.find("| Methods | R Precision Top 1↑ | Top 2↑ | Top 3↑ | FID↓ | MM Dist↓ | Diversity→ | MModality↑ |"),
            std::string::npos);
  EXPECT_NE(md.find("| Ground Truth | "), std::string::npos);
  EXPECT_NE(md.find("±"), std::string::npos);
  EXPECT_NE(md.find("| in-between | 25–75% |"), std::string::npos);
  EXPECT_NE(md.find("Swap rate"), std::string::npos);
  const auto json = nlohmann::json::parse(report.to_json());
  EXPECT_EQ(json["rows"][0]["name"], "Ground Truth");
  EXPECT_TRUE(json["rows"][4].contains("mmodality"));
  EXPECT_EQ(json["editing"].size(), 3u);

  // Interaction accuracy: the same kinds in every row; the ground truth graded against itself,
  // the generated row over every clip of every repetition.
  int64_t graded = 0, generated = 0;
  double generated_error = 0;
  for (const auto& k : report.rows[0].accuracy) {
    graded += k.clips;
    EXPECT_DOUBLE_EQ(k.pelvis_error_cm, 0.0) << k.kind;
    EXPECT_DOUBLE_EQ(k.facing_error_deg, 0.0) << k.kind;
  }
  EXPECT_EQ(graded, report.clips);
  for (const auto& row : report.rows) ASSERT_EQ(row.accuracy.size(), report.rows[0].accuracy.size()) << row.name;
  for (const auto& k : report.rows[4].accuracy) {
    generated += k.clips;
    generated_error += k.pelvis_error_cm;
  }
  EXPECT_EQ(generated, report.clips * report.repetitions);
  EXPECT_GT(generated_error, 0.0);  // a random model does not keep the data's distance
  EXPECT_NE(md.find("| Relation: pelvis distance error (cm)↓ · facing error (°)↓ · interpenetration↓ | Ground Truth |"),
            std::string::npos);
  EXPECT_EQ(json["rows"][4]["interaction_accuracy"].size(), report.rows[4].accuracy.size());
}

TEST(Evaluation, GradesTheDefiningContactOfContactKinds) {
  auto o = small_evaluation();
  o.data = {test::handshake_folder()};
  o.batch_size = 3;
  o.repetitions = 1;
  o.mm_texts = 0;
  o.edit_clips = 0;
  o.edit_accuracy_clips = 0;
  o.sequence_clips = 0;
  const auto report = evaluate(o);
  ASSERT_EQ(report.rows[0].accuracy.size(), 2u);
  const auto& truth = report.rows[0].accuracy[0];
  EXPECT_EQ(truth.kind, "handshake");
  ASSERT_TRUE(truth.contact_kind);
  EXPECT_DOUBLE_EQ(truth.contact_rate, 1.0);
  EXPECT_NEAR(truth.best_median_cm, 0.0, 1e-3);
  EXPECT_FALSE(report.rows[0].accuracy[1].contact_kind);  // the wave
  for (const auto& row : report.rows) {
    EXPECT_TRUE(row.accuracy[0].contact_kind) << row.name;
    EXPECT_GE(row.accuracy[0].contact_rate, 0.0);
    EXPECT_LE(row.accuracy[0].contact_rate, 1.0);
  }
  // A random model's hands do not meet where the data's do.
  EXPECT_GT(report.rows[4].accuracy[0].best_median_cm, 5.0);
  const auto md = report.to_markdown();
  EXPECT_NE(md.find("| handshake (3) | 1.00 · 0.0 / 0.0 · 0.00 |"), std::string::npos) << md;
}

TEST(Evaluation, SameSeedSameFigures) {
  auto o = small_evaluation();
  o.edit_clips = 0;
  o.mm_texts = 0;
  o.edit_accuracy_clips = 0;
  o.sequence_clips = 0;
  auto a = evaluate(o), b = evaluate(o);
  EXPECT_EQ(a.rows[4].top3.mean, b.rows[4].top3.mean);
  EXPECT_EQ(a.rows[4].fid.mean, b.rows[4].fid.mean);
  EXPECT_EQ(a.rows[4].physics.jitter, b.rows[4].physics.jitter);
  EXPECT_EQ(a.rows[1].fid.mean, b.rows[1].fid.mean);
  EXPECT_EQ(a.rows[3].fid.mean, b.rows[3].fid.mean);  // the TRT's residual layers are seeded too
  EXPECT_TRUE(a.edits.empty());
  o.seed = 1;
  const auto c = evaluate(o);
  EXPECT_NE(c.rows[4].fid.mean, a.rows[4].fid.mean);
  EXPECT_NE(c.rows[3].fid.mean, a.rows[3].fid.mean);
}

TEST(Evaluation, ReportNamesTheSplitAndTheSampling) {
  EvaluationReport report;
  report.split = "val";
  report.clips = 12;
  report.sampling.cfg_trt = 2.5;
  const auto md = report.to_markdown();
  EXPECT_EQ(md.rfind("Val split: 12 clips", 0), 0u);
  EXPECT_NE(md.find("Sampling: --iterations 12 --cfg-tmt 2 --cfg-trt 2.5 --temperature 1 --top-k 0"), std::string::npos);
  const auto json = nlohmann::json::parse(report.to_json());
  EXPECT_EQ(json["split"], "val");
  EXPECT_EQ(json["sampling"]["cfg_trt"], 2.5);
  EXPECT_EQ(json["sampling"]["iterations"], 12);
}

TEST(Evaluation, BadOptionsAreRefused) {
  auto o = small_evaluation();
  o.repetitions = 0;
  test::expect_error<InvalidArgument>([&] { evaluate(o); }, {"repetitions", ">= 1"});
  o = small_evaluation();
  o.mm_generations = 65;
  test::expect_error<InvalidArgument>([&] { evaluate(o); }, {"mm_generations", "<= 64"});
  o = small_evaluation();
  o.batch_size = 2;
  test::expect_error<InvalidArgument>([&] { evaluate(o); }, {"batch_size"});
  o = small_evaluation();
  o.data = {};
  test::expect_error<InvalidArgument>([&] { evaluate(o); }, {"data"});
  o = small_evaluation();
  o.evaluator = "/nonexistent/evaluator.ckpt";
  EXPECT_THROW(evaluate(o), IoError);
}

}  // namespace
}  // namespace hitmm
