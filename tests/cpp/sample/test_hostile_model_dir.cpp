// A model folder and the Pipeline against damaged files and values outside their ranges
// (issue 26): every stage file checked against the manifest's checksum, manifests with wrong
// types named, a symlink loop an IoError, seeds outside [0, 2^63-1] and other frame rates refused.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/sequence.h"
#include "../test_errors.h"
#include "tiny_model.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;
using test::expect_error;

void flip_one_bit(const fs::path& path, size_t offset_from_end) {
  std::string bytes = read_file(path.string(), file_limits::checkpoint);
  bytes[bytes.size() - offset_from_end] ^= 0x10;
  write_file_atomic(path.string(), bytes);
}

nlohmann::json manifest_of(const std::string& dir) {
  return nlohmann::json::parse(read_file((fs::path(dir) / "manifest.json").string(), file_limits::manifest));
}

void write_manifest_json(const std::string& dir, const nlohmann::json& j) {
  write_file_atomic((fs::path(dir) / "manifest.json").string(), j.dump(2));
}

TEST(ModelDirChecksums, EveryStageFileIsListedAndAFlippedBitIsRefusedNamingTheFile) {
  const auto dir = test::make_tiny_model("checksums");
  const auto checksums = manifest_of(dir).at("checksums");
  for (const char* file : {"tokenizer.ckpt", "text_encoder.pt", "tmt.ckpt", "trt.ckpt", "length.ckpt",
                           "placement.ckpt"}) {
    EXPECT_TRUE(checksums.contains(file)) << file;
  }
  EXPECT_NO_THROW(load_model_dir(dir));
  flip_one_bit(fs::path(dir) / "text_encoder.pt", 1000);  // inside the weights: torch would load it
  expect_error<FormatError>([&] { load_model_dir(dir); }, {"text_encoder.pt", "checksum"});
}

TEST(ModelDirChecksums, AManifestWithoutChecksumsStillLoads) {
  const auto dir = test::make_tiny_model("no_checksums");
  auto j = manifest_of(dir);
  j.erase("checksums");
  write_manifest_json(dir, j);
  EXPECT_NO_THROW(load_model_dir(dir));
  j["checksums"] = {{"tokenizer.ckpt", "0000000000000000"}};
  write_manifest_json(dir, j);
  expect_error<FormatError>([&] { load_model_dir(dir); }, {"manifest.json", "text_encoder.pt"});
}

TEST(ModelDirManifest, WrongTypesAreFormatErrorsNamingTheField) {
  const auto dir = test::make_tiny_model("manifest_types");
  const auto good = manifest_of(dir);
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"version", "1"}, {"fps", "thirty"}, {"fps", -30}, {"format", 1}, {"stages", "all"},
           {"text_encoder", 5}, {"checksums", "none"}}) {
    auto bad = good;
    bad[key] = value;
    write_manifest_json(dir, bad);
    expect_error<FormatError>([&] { load_model_dir(dir); }, {"manifest.json", key});
  }
}

TEST(ModelDirManifest, ANumberTooLargeIsAFormatErrorNotACrash) {
  // Found by libFuzzer (fuzz_vocabulary): nlohmann's out_of_range escaped the parse_error catch.
  const auto dir = test::make_tiny_model("manifest_overflow");
  write_file_atomic((fs::path(dir) / "manifest.json").string(), "{\"fps\": 6E6664}");
  expect_error<FormatError>([&] { load_model_dir(dir); }, {"manifest.json", "not valid JSON"});
}

TEST(ModelDirManifest, ASymlinkLoopIsAnIoErrorNamingTheFolder) {
  const fs::path loop = fs::temp_directory_path() / ("hitmm_loop_" + std::to_string(::getpid()));
  fs::remove(loop);
  fs::create_symlink(loop, loop);
  expect_error<IoError>([&] { load_model_dir(loop.string()); }, {loop.string()});
  fs::remove(loop);
}

const Pipeline& tiny() {
  static const Pipeline pipeline = Pipeline::load(test::make_tiny_model("hostile_pipeline"));
  return pipeline;
}

TEST(PipelineSeeds, SeedsAbove2To63Minus1AreRefusedWithTheRange) {
  GenerateOptions o;
  o.text = "two people hug";
  o.frames = 21;
  o.sampling.iterations = 2;
  o.seed = max_seed + 1;
  expect_error<InvalidArgument>([&] { tiny().generate(o); }, {"seed = 9223372036854775808", "[0, 9223372036854775807]"});
  o.seed = ~uint64_t{0};
  expect_error<InvalidArgument>([&] { tiny().generate(o); }, {"seed"});
  o.seed = max_seed;
  EXPECT_EQ(tiny().generate(o).interactions[0].seed, INT64_MAX);
  SequenceOptions s;
  s.segments = {{"two people hug", 1.0, EditPersons::both}, {"they wave", 1.0, EditPersons::both}};
  s.seed = max_seed;
  expect_error<InvalidArgument>([&] { generate_sequence(tiny(), s); }, {"seed", "9223372036854775806"});
}

TEST(PipelineEdit, AnInteractionAtAnotherFrameRateIsRefused) {
  GenerateOptions g;
  g.text = "two people hug";
  g.frames = 41;
  g.sampling.iterations = 2;
  auto source = tiny().generate(g).interactions[0];
  source.fps = 60.0;
  EditOptions o;
  o.text = "two people shake hands";
  o.start = 5;
  o.end = 20;
  expect_error<InvalidArgument>([&] { tiny().edit(source, o); }, {"60", "fps", "resample"});
  source.fps = 30.0;
  o.seed = max_seed + 1;
  expect_error<InvalidArgument>([&] { tiny().edit(source, o); }, {"seed"});
}

}  // namespace
}  // namespace hitmm
