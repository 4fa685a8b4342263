#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "tokenizer_test_support.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

using test::message_of;

using test::feature_batch;
using test::tiny_config;

std::string temp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "hitmm_tokenizer_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}


void train_steps(RvqVae& model, const test::FeatureBatch& batch, at::Generator& gen, int n) {
  model->train();
  torch::optim::Adam optim(model->parameters(), torch::optim::AdamOptions(1e-3));
  for (int i = 0; i < n; ++i) {
    optim.zero_grad();
    model->forward(batch.features, batch.normalizer.mean(), batch.normalizer.std(), gen)
        .losses.total.backward();
    optim.step();
  }
}

// A file in the checkpoint's envelope whose payload holds `config` but `weights`' tensors.
void write_envelope(const std::string& path, const TokenizerConfig& config, const RvqVae& weights,
                    const std::string& normalizer_json, int version = tokenizer_format_version) {
  torch::serialize::OutputArchive archive;
  archive.write("config", c10::IValue(config.to_json()));
  archive.write("normalizer", c10::IValue(normalizer_json));
  archive.write("metadata", c10::IValue(std::string("{}")));
  torch::serialize::OutputArchive model(archive.compilation_unit());
  weights->save(model);
  archive.write("model", model);
  std::ostringstream stream;
  archive.save_to(stream);
  const std::string payload = stream.str();
  const std::string header =
      std::string("{\"format_version\":") + std::to_string(version) +
      ",\"kind\":\"hitmm.tokenizer\",\"payload_bytes\":" + std::to_string(payload.size()) +
      ",\"payload_fnv1a64\":\"" + fnv1a64_hex(payload) + "\"}\n";
  write_file_atomic(path, header + payload);
}

TEST(Tokenizer, SaveLoadGivesIdenticalOutputsBuffersAndResumedTraining) {
  auto batch = feature_batch(3, 20, 40);
  torch::manual_seed(41);
  RvqVae model(tiny_config());
  auto gen = seeded_generator(42);
  train_steps(model, batch, gen, 2);
  const std::string path = temp_path("roundtrip.tok");
  save_tokenizer(path, model, batch.normalizer.to_json(), R"({"step": 2})");

  auto loaded = load_tokenizer(path);
  EXPECT_EQ(loaded.config, model->config());
  EXPECT_EQ(loaded.metadata_json, R"({"step": 2})");
  EXPECT_TRUE(torch::equal(loaded.normalizer.mean(), batch.normalizer.mean()));
  auto params = model->named_parameters();
  auto loaded_params = loaded.model->named_parameters();
  ASSERT_EQ(params.size(), loaded_params.size());
  for (const auto& p : params) {
    ASSERT_TRUE(loaded_params.contains(p.key())) << p.key();
    EXPECT_TRUE(torch::equal(p.value(), loaded_params[p.key()])) << p.key();
  }
  auto buffers = model->named_buffers();
  auto loaded_buffers = loaded.model->named_buffers();
  ASSERT_EQ(buffers.size(), 4u * 3u);
  ASSERT_EQ(buffers.size(), loaded_buffers.size());
  for (const auto& b : buffers) {
    ASSERT_TRUE(loaded_buffers.contains(b.key())) << b.key();
    EXPECT_TRUE(torch::equal(b.value(), loaded_buffers[b.key()])) << b.key();
  }
  EXPECT_TRUE(loaded.model->quantizer->layer(0)->is_initialized());

  model->eval();
  auto lengths = torch::tensor({20, 7, 13}, torch::kLong);
  auto tokens = model->encode(batch.features, lengths);
  EXPECT_TRUE(torch::equal(loaded.model->encode(batch.features, lengths), tokens));
  EXPECT_TRUE(torch::equal(loaded.model->decode(tokens), model->decode(tokens)));

  // Resuming: the same step with the same generator state changes both identically.
  auto gen_a = seeded_generator(43), gen_b = seeded_generator(43);
  train_steps(model, batch, gen_a, 1);
  train_steps(loaded.model, batch, gen_b, 1);
  EXPECT_TRUE(torch::equal(model->quantizer->layer(0)->code_sum,
                           loaded.model->quantizer->layer(0)->code_sum));
  EXPECT_TRUE(
      torch::equal(model->encoder->conv_in->weight, loaded.model->encoder->conv_in->weight));
}

class CheckpointRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    batch_ = feature_batch(2, 12, 50);
    torch::manual_seed(51);
    model_ = RvqVae(tiny_config());
    path_ = temp_path("refusal.tok");
    save_tokenizer(path_, model_, batch_.normalizer.to_json());
    bytes_ = read_file(path_, hitmm::file_limits::checkpoint);
  }
  std::string refusal(const std::string& bytes) {
    const std::string bad = temp_path("bad.tok");
    write_file_atomic(bad, bytes);
    auto msg = message_of<FormatError>([&] { load_tokenizer(bad); });
    EXPECT_NE(msg.find(bad), std::string::npos) << "the message names the file: " << msg;
    return msg;
  }
  test::FeatureBatch batch_;
  RvqVae model_{nullptr};
  std::string path_, bytes_;
};

TEST_F(CheckpointRefusal, CorruptedBytesAreRefused) {
  ASSERT_NO_THROW(load_tokenizer(path_));
  for (size_t at : {bytes_.size() / 2, bytes_.size() - 10, bytes_.find('\n') + 40}) {
    auto corrupted = bytes_;
    corrupted[at] = static_cast<char>(corrupted[at] ^ 0x5a);
    auto msg = refusal(corrupted);
    EXPECT_NE(msg.find("corrupted"), std::string::npos) << msg;
  }
}

TEST_F(CheckpointRefusal, TruncatedFilesAreRefused) {
  auto msg = refusal(bytes_.substr(0, bytes_.size() - 100));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  refusal(bytes_.substr(0, bytes_.find('\n') / 2));
  refusal("");
  msg = refusal(bytes_ + "extra");
  EXPECT_NE(msg.find("unexpected bytes"), std::string::npos) << msg;
}

TEST_F(CheckpointRefusal, WrongKindOrVersionIsRefused) {
  auto other_kind = bytes_;
  other_kind.replace(other_kind.find("hitmm.tokenizer"), 15, "hitmm.tmt.model");
  auto msg = refusal(other_kind);
  EXPECT_NE(msg.find("hitmm.tmt.model"), std::string::npos) << msg;
  refusal(batch_.normalizer.to_json());

  const std::string future = temp_path("future.tok");
  const int next = tokenizer_format_version + 1;
  write_envelope(future, model_->config(), model_, batch_.normalizer.to_json(), next);
  msg = message_of<FormatError>([&] { load_tokenizer(future); });
  EXPECT_NE(msg.find("format version " + std::to_string(next)), std::string::npos) << msg;
}

TEST_F(CheckpointRefusal, WeightsThatDoNotMatchTheConfigAreRefused) {
  auto wider = tiny_config();
  wider.conv.width = 48;
  const std::string path = temp_path("mismatch.tok");
  write_envelope(path, wider, model_, batch_.normalizer.to_json());
  auto msg = message_of<FormatError>([&] { load_tokenizer(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("the config needs"), std::string::npos) << msg;

  auto deeper = tiny_config();
  deeper.quantizer.n_layers = 4;
  write_envelope(path, deeper, model_, batch_.normalizer.to_json());
  msg = message_of<FormatError>([&] { load_tokenizer(path); });
  EXPECT_NE(msg.find("do not match the config"), std::string::npos) << msg;

  write_envelope(path, model_->config(), model_, "{\"format\": \"nonsense\"}");
  EXPECT_THROW(load_tokenizer(path), FormatError);
}

TEST_F(CheckpointRefusal, BadSaveArgumentsAndMissingFiles) {
  EXPECT_THROW(save_tokenizer(temp_path("x.tok"), model_, "not json"), InvalidArgument);
  EXPECT_THROW(save_tokenizer(temp_path("x.tok"), model_, batch_.normalizer.to_json(), "[1]"),
               InvalidArgument);
  auto small = Normalizer(torch::zeros({3}), torch::ones({3}));
  EXPECT_THROW(save_tokenizer(temp_path("x.tok"), model_, small.to_json()), InvalidArgument);
  EXPECT_THROW(load_tokenizer(temp_path("does_not_exist.tok")), IoError);
}

}  // namespace
}  // namespace hitmm
