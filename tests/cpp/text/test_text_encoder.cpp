#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>
#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/text/text_config.h"
#include "hitmm/text/text_transformer.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

const std::vector<std::string> kCaptions = {
    "one person waves at the other", "two people hug each other tightly",
    "a person pushes the other person away", "someone kicks the ball to a friend"};

TextEncoderConfig small_config(int64_t vocab_size) {
  TextEncoderConfig c;
  c.vocab_size = vocab_size;
  c.width = 32;
  c.n_layers = 2;
  c.n_heads = 4;
  c.ffn_width = 64;
  c.dropout = 0.1;
  return c;
}

TEST(TextEncoderConfig, DefaultsAreValidAndSmall) {
  TextEncoderConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.width, 128);
  EXPECT_EQ(c.n_layers, 2);
  EXPECT_EQ(c.n_heads, 4);
  EXPECT_EQ(c.max_tokens, 65);
}

TEST(TextEncoderConfig, ValidateNamesTheFieldAndRange) {
  TextEncoderConfig c;
  c.n_heads = 3;
  auto heads = test::message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(heads.find("multiple of n_heads"), std::string::npos) << heads;
  c = TextEncoderConfig{};
  c.dropout = 1.0;
  auto dropout = test::message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(dropout.find("dropout = 1"), std::string::npos) << dropout;
  EXPECT_NE(dropout.find("[0, 1)"), std::string::npos) << dropout;
  c = TextEncoderConfig{};
  c.pooling = "max";
  EXPECT_THROW(c.validate(), InvalidArgument);
  c = TextEncoderConfig{};
  c.vocab_size = 2;
  auto vocab = test::message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(vocab.find("vocab_size = 2 is outside the allowed range [4, "), std::string::npos);
}

TEST(TextEncoderConfig, JsonRoundTripAndErrors) {
  auto c = small_config(100);
  c.pooling = "cls";
  EXPECT_EQ(TextEncoderConfig::from_json(c.to_json(), "cfg"), c);
  EXPECT_EQ(TextEncoderConfig::from_json("{\"width\": 64}", "cfg").width, 64);
  for (const std::string bad : {"{\"width\": \"wide\"}", "{\"depth\": 3}", "[]", "{",
                                "{\"n_heads\": 5}", "{\"dropout\": -0.5}"}) {
    auto message =
        test::message_of<FormatError>([&] { TextEncoderConfig::from_json(bad, "cfg.json"); });
    EXPECT_EQ(message.rfind("cfg.json: ", 0), 0u) << message;
  }
}

TEST(TextEncoder, OutputShapesAndPaddingMask) {
  auto vocabulary = Vocabulary::build(kCaptions);
  BuiltinTextEncoder encoder(vocabulary, small_config(vocabulary.size()), 1);
  encoder.network()->eval();
  EXPECT_EQ(encoder.kind(), "builtin");
  EXPECT_EQ(encoder.dim(), 32);
  auto features = encoder.features({"a person waves", "two people hug each other tightly", "hi"});
  EXPECT_EQ(features.sentence.sizes(), (std::vector<int64_t>{3, 32}));
  EXPECT_EQ(features.tokens.sizes(), (std::vector<int64_t>{3, 7, 32}));  // [CLS] + 6 words
  EXPECT_EQ(features.padding_mask.sizes(), (std::vector<int64_t>{3, 7}));
  EXPECT_EQ(features.padding_mask.sum().item<int64_t>(), 3 + 0 + 5);
  EXPECT_EQ(features.tokens[2].narrow(0, 2, 5).abs().sum().item<float>(), 0.0f);
  EXPECT_TRUE(torch::isfinite(features.sentence).all().item<bool>());
  auto cond = encoder.encode({"a person waves"});
  EXPECT_EQ(cond.sizes(), (std::vector<int64_t>{1, 32}));
  EXPECT_EQ(cond.scalar_type(), torch::kFloat32);
}

TEST(TextEncoder, SentenceVectorDoesNotDependOnPadding) {
  auto vocabulary = Vocabulary::build(kCaptions);
  for (const std::string pooling : {"mean", "cls"}) {
    auto config = small_config(vocabulary.size());
    config.pooling = pooling;
    BuiltinTextEncoder encoder(vocabulary, config, 3);
    encoder.network()->eval();
    torch::NoGradGuard no_grad;
    auto alone = encoder.features({"a person waves"});
    auto batched = encoder.features(
        {"a person waves", "someone kicks the ball to a friend and then the other person pushes"});
    EXPECT_TRUE(torch::allclose(alone.sentence[0], batched.sentence[0], 1e-5, 1e-6)) << pooling;
    EXPECT_TRUE(torch::allclose(alone.tokens[0], batched.tokens[0].narrow(0, 0, 4), 1e-5, 1e-6));
  }
}

TEST(TextEncoder, DeterministicUnderASeed) {
  auto vocabulary = Vocabulary::build(kCaptions);
  auto config = small_config(vocabulary.size());
  BuiltinTextEncoder a(vocabulary, config, 42);
  BuiltinTextEncoder b(vocabulary, config, 42);
  BuiltinTextEncoder c(vocabulary, config, 43);
  for (auto* e : {&a, &b, &c}) e->network()->eval();
  auto pa = a.network()->parameters();
  auto pb = b.network()->parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(a.encode(kCaptions), b.encode(kCaptions)));
  EXPECT_FALSE(torch::allclose(a.encode(kCaptions), c.encode(kCaptions)));
}

TEST(TextEncoder, RefusesBadIdsAndMismatchedVocabulary) {
  auto vocabulary = Vocabulary::build(kCaptions);
  auto config = small_config(vocabulary.size());
  BuiltinTextEncoder encoder(vocabulary, config, 1);
  auto& net = encoder.network();
  auto range = test::message_of<InvalidArgument>([&] {
    net->forward(torch::tensor({{2, 999}}, torch::kInt64));
  });
  EXPECT_NE(range.find("ids"), std::string::npos) << range;
  EXPECT_THROW(net->forward(torch::zeros({2, 3}, torch::kInt64)), InvalidArgument);  // all [PAD]
  EXPECT_THROW(net->forward(torch::ones({2, 3}, torch::kFloat32)), InvalidArgument);
  EXPECT_THROW(net->forward(torch::full({1, 66}, kClsId, torch::kInt64)), InvalidArgument);
  config.vocab_size += 1;
  auto mismatch =
      test::message_of<InvalidArgument>([&] { BuiltinTextEncoder(vocabulary, config, 1); });
  EXPECT_NE(mismatch.find("vocab_size"), std::string::npos);
  EXPECT_THROW(encoder.encode({"fine", ""}), InvalidArgument);
}

TEST(TextEncoder, SaveLoadRoundTrip) {
  auto vocabulary = Vocabulary::build(kCaptions);
  BuiltinTextEncoder encoder(vocabulary, small_config(vocabulary.size()), 5);
  encoder.network()->eval();
  test::ScratchDir dir;
  encoder.save(dir.file("text.pt"));
  auto loaded = BuiltinTextEncoder::load(dir.file("text.pt"));
  loaded.network()->eval();
  EXPECT_EQ(loaded.vocabulary(), vocabulary);
  EXPECT_EQ(loaded.config(), encoder.config());
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(loaded.encode(kCaptions), encoder.encode(kCaptions)));
  test::write_bytes(dir.file("junk.pt"), "not an archive");
  auto junk = test::message_of<FormatError>([&] { BuiltinTextEncoder::load(dir.file("junk.pt")); });
  EXPECT_NE(junk.find("junk.pt"), std::string::npos);
  EXPECT_THROW(BuiltinTextEncoder::load(dir.file("missing.pt")), IoError);
}

// Four caption templates that differ by their verb; the encoder + a linear head must learn to
// tell them apart on captions whose filler words were never seen together in training.
TEST(TextEncoder, LearnsToClassifyCaptionsByVerb) {
  const std::vector<std::string> verbs = {"waves at", "hugs", "pushes", "kicks"};
  const std::vector<std::string> subjects = {"a person", "one man",  "the woman",
                                             "someone",  "a dancer", "the boy"};
  const std::vector<std::string> objects = {"the other person", "his friend",    "her partner",
                                            "the man",          "the other one", "a girl"};
  const std::vector<std::string> adverbs = {"slowly", "quickly", "gently",
                                            "twice",  "happily", "again"};
  std::vector<std::pair<std::string, int64_t>> all;
  for (std::size_t v = 0; v < verbs.size(); ++v)
    for (const auto& s : subjects)
      for (const auto& o : objects)
        for (std::size_t a = 0; a < adverbs.size(); ++a) {
          auto caption = a % 2 == 0 ? s + " " + verbs[v] + " " + o + " " + adverbs[a]
                                    : adverbs[a] + " " + s + " " + verbs[v] + " " + o;
          all.emplace_back(caption, static_cast<int64_t>(v));
        }
  std::mt19937 rng(11);
  std::shuffle(all.begin(), all.end(), rng);
  const std::size_t n_train = 400;
  const std::size_t n_test = 200;
  std::vector<std::string> train_captions;
  for (std::size_t i = 0; i < n_train; ++i) train_captions.push_back(all[i].first);
  auto vocabulary = Vocabulary::build(train_captions);

  auto config = small_config(vocabulary.size());
  config.dropout = 0.0;
  torch::manual_seed(0);
  BuiltinTextEncoder encoder(vocabulary, config, 7);
  torch::nn::Linear head(config.width, static_cast<int64_t>(verbs.size()));
  auto params = encoder.network()->parameters();
  for (auto& p : head->parameters()) params.push_back(p);
  torch::optim::Adam optimizer(params, torch::optim::AdamOptions(3e-3));

  const std::size_t batch_size = 32;
  double last_loss = 0.0;
  for (int step = 0; step < 150; ++step) {
    std::vector<std::string> texts;
    std::vector<int64_t> labels;
    for (std::size_t k = 0; k < batch_size; ++k) {
      const auto& item = all[(step * batch_size + k) % n_train];
      texts.push_back(item.first);
      labels.push_back(item.second);
    }
    auto logits = head(encoder.encode(texts));  // [B, 4]
    auto loss = torch::nn::functional::cross_entropy(logits, torch::tensor(labels));
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    last_loss = loss.item<double>();
  }
  encoder.network()->eval();
  torch::NoGradGuard no_grad;
  std::vector<std::string> texts;
  std::vector<int64_t> labels;
  for (std::size_t i = n_train; i < n_train + n_test; ++i) {
    texts.push_back(all[i].first);
    labels.push_back(all[i].second);
  }
  auto predicted = head(encoder.encode(texts)).argmax(1);
  double accuracy = predicted.eq(torch::tensor(labels)).to(torch::kFloat64).mean().item<double>();
  EXPECT_LT(last_loss, 0.05);
  EXPECT_GE(accuracy, 0.98) << "held-out accuracy " << accuracy;
}

}  // namespace
}  // namespace hitmm
