#include <gtest/gtest.h>

#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/tokenizer_config.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

using test::message_of;


TEST(TokenizerConfig, NamedConfigsAreValidAndHoldThePaperSizes) {
  auto paper = TokenizerConfig::named("paper");
  EXPECT_NO_THROW(paper.validate());
  EXPECT_EQ(paper.quantizer.n_layers, 6);
  EXPECT_EQ(paper.quantizer.n_codes, 512);
  EXPECT_EQ(paper.quantizer.code_dim, 512);
  EXPECT_EQ(paper.conv.width, 512);
  EXPECT_EQ(paper.downsampling(), 4);
  EXPECT_DOUBLE_EQ(paper.loss.commitment, 0.02);
  EXPECT_DOUBLE_EQ(paper.quantizer.ema_decay, 0.99);
  EXPECT_DOUBLE_EQ(paper.quantizer.quantize_dropout_prob, 0.2);
  EXPECT_FALSE(paper.quantizer.gumbel_sampling);
  auto def = TokenizerConfig::named("default");
  EXPECT_NO_THROW(def.validate());
  EXPECT_EQ(def.downsampling(), 4);
  EXPECT_EQ(def.quantizer.n_layers, 6);
  EXPECT_THROW(TokenizerConfig::named("huge"), InvalidArgument);
}

TEST(TokenizerConfig, JsonRoundTrips) {
  auto c = TokenizerConfig::paper();
  c.quantizer.gumbel_sampling = true;
  c.loss.velocity = 0.25;
  auto back = TokenizerConfig::from_json(c.to_json(), "test");
  EXPECT_EQ(back, c);
  EXPECT_EQ(TokenizerConfig::from_json("{}", "test"), TokenizerConfig());
}

TEST(TokenizerConfig, ValidateNamesTheFieldAndRange) {
  auto c = TokenizerConfig::default_config();
  c.quantizer.n_codes = 1;
  auto msg = message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(msg.find("quantizer.n_codes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[2, 65536]"), std::string::npos) << msg;
  c = TokenizerConfig::default_config();
  c.quantizer.ema_decay = 1.0;
  msg = message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(msg.find("quantizer.ema_decay"), std::string::npos) << msg;
  c = TokenizerConfig::default_config();
  c.loss.bone_length = -1;
  msg = message_of<InvalidArgument>([&] { c.validate(); });
  EXPECT_NE(msg.find("loss.bone_length"), std::string::npos) << msg;
}

TEST(TokenizerConfig, FromJsonRefusesBadFields) {
  auto msg = message_of<FormatError>(
      [] { TokenizerConfig::from_json(R"({"conv": {"widht": 3}})", "cfg.json"); });
  EXPECT_NE(msg.find("cfg.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("conv.widht"), std::string::npos) << msg;
  msg = message_of<FormatError>(
      [] { TokenizerConfig::from_json(R"({"quantizer": {"n_layers": "six"}})", "cfg.json"); });
  EXPECT_NE(msg.find("quantizer.n_layers"), std::string::npos) << msg;
  msg = message_of<FormatError>(
      [] { TokenizerConfig::from_json(R"({"quantizer": {"n_layers": 0}})", "cfg.json"); });
  EXPECT_NE(msg.find("quantizer.n_layers"), std::string::npos) << msg;
  EXPECT_THROW(TokenizerConfig::from_json("{not json", "cfg.json"), FormatError);
  EXPECT_THROW(TokenizerConfig::from_json("[1, 2]", "cfg.json"), FormatError);
}

}  // namespace
}  // namespace hitmm
