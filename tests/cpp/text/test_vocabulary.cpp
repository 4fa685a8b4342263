#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/text/token_batch.h"
#include "hitmm/text/vocabulary.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

const std::vector<std::string> kCaptions = {"A person waves.", "The other person waves back!",
                                            "a person hugs the other", "Zebra apple apple",
                                            "the person bows"};
// counts: person 4, the 3, apple 2, a 2, waves 2, other 2, back 1, bows 1, hugs 1, zebra 1

TEST(Vocabulary, SpecialTokensComeFirst) {
  Vocabulary empty;
  EXPECT_EQ(empty.size(), kNumSpecialTokens);
  EXPECT_EQ(empty.word_of(kPadId), "[PAD]");
  EXPECT_EQ(empty.word_of(kUnkId), "[UNK]");
  EXPECT_EQ(empty.word_of(kClsId), "[CLS]");
  EXPECT_EQ(empty.id_of("[PAD]"), kUnkId);  // a special token is never a word
}

TEST(Vocabulary, BuildOrdersByCountThenAlphabetically) {
  auto v = Vocabulary::build(kCaptions);
  const std::vector<std::string> expected = {"[PAD]", "[UNK]", "[CLS]", "person", "the",
                                             "a",     "apple", "other", "waves",  "back",
                                             "bows",  "hugs",  "zebra"};
  EXPECT_EQ(v.words(), expected);
  EXPECT_EQ(v.id_of("person"), 3);
  EXPECT_EQ(v.count_of(3), 4);
  EXPECT_EQ(v.count_of(kPadId), 0);
  std::vector<std::string> reversed(kCaptions.rbegin(), kCaptions.rend());
  EXPECT_EQ(Vocabulary::build(reversed), v);  // caption order does not matter
  EXPECT_THROW(v.word_of(v.size()), InvalidArgument);
}

TEST(Vocabulary, MinCountAndMaxWords) {
  VocabularyOptions options;
  options.min_count = 2;
  auto v = Vocabulary::build(kCaptions, options);
  EXPECT_EQ(v.size(), kNumSpecialTokens + 6);
  EXPECT_FALSE(v.contains("zebra"));
  EXPECT_TRUE(v.contains("waves"));
  options.max_words = 2;
  auto top = Vocabulary::build(kCaptions, options);
  EXPECT_EQ(top.words(), (std::vector<std::string>{"[PAD]", "[UNK]", "[CLS]", "person", "the"}));
  options.min_count = 0;
  auto message = test::message_of<InvalidArgument>([&] { Vocabulary::build(kCaptions, options); });
  EXPECT_NE(message.find("min_count = 0 is outside the allowed range [1, inf)"), std::string::npos);
}

TEST(Vocabulary, BuildRefusesInvalidUtf8NamingTheCaption) {
  auto message = test::message_of<InvalidArgument>([] {
    Vocabulary::build({"fine caption", "bad \xC3"});
  });
  EXPECT_NE(message.find("captions[1]"), std::string::npos) << message;
  EXPECT_NE(message.find("UTF-8 is required"), std::string::npos) << message;
}

TEST(Vocabulary, ANumberTooLargeIsAFormatErrorNotACrash) {
  // Found by libFuzzer (fuzz/corpus/vocabulary/number_overflow): nlohmann's out_of_range for
  // "6E6664" escaped the reader's parse_error catch and ended the process.
  auto message = test::message_of<FormatError>([] { Vocabulary::from_json("6E6664{", "v.json"); });
  EXPECT_NE(message.find("v.json"), std::string::npos) << message;
  EXPECT_NE(message.find("invalid JSON"), std::string::npos) << message;
}

TEST(Vocabulary, EncodeCountsUnknownWords) {
  auto v = Vocabulary::build(kCaptions);
  auto known = v.encode("The person waves", 65);
  EXPECT_EQ(known.ids, (std::vector<int64_t>{kClsId, v.id_of("the"), 3, v.id_of("waves")}));
  EXPECT_EQ(known.n_words, 3);
  EXPECT_EQ(known.n_unknown, 0);
  EXPECT_FALSE(known.only_unknown());

  auto mixed = v.encode("the person juggles flamingos", 65);
  EXPECT_EQ(mixed.ids, (std::vector<int64_t>{kClsId, v.id_of("the"), 3, kUnkId, kUnkId}));
  EXPECT_EQ(mixed.n_unknown, 2);

  auto unknown = v.encode("Juggling flamingos!", 65);
  EXPECT_EQ(unknown.n_unknown, 2);
  EXPECT_TRUE(unknown.only_unknown());
}

TEST(Vocabulary, EncodeTruncatesAtMaxTokensAndValidates) {
  auto v = Vocabulary::build(kCaptions);
  auto e = v.encode("a person waves the other person", 4);
  EXPECT_EQ(e.ids.size(), 4u);
  EXPECT_EQ(e.n_words, 6);
  EXPECT_EQ(e.n_truncated, 3);
  EXPECT_THROW(v.encode("a person", 1), InvalidArgument);
  auto message = test::message_of<InvalidArgument>([&] { v.encode("", 65); });
  EXPECT_NE(message.find("text"), std::string::npos);
}

TEST(Vocabulary, TokenBatchPadsToTheLongestCaption) {
  auto v = Vocabulary::build(kCaptions);
  auto batch = make_token_batch(v, {"a person", "the other person waves back", "zzz"}, 65);
  ASSERT_EQ(batch.ids.sizes(), (std::vector<int64_t>{3, 6}));
  EXPECT_EQ(batch.ids[0][3].item<int64_t>(), kPadId);
  EXPECT_TRUE(batch.padding_mask[0][3].item<bool>());
  EXPECT_FALSE(batch.padding_mask[1][5].item<bool>());
  EXPECT_EQ(batch.n_unknown, (std::vector<int64_t>{0, 0, 1}));
  EXPECT_EQ(batch.n_words, (std::vector<int64_t>{2, 5, 1}));
  auto fixed = make_token_batch(v, {"a person"}, 10, /*pad_to_max_tokens=*/true);
  EXPECT_EQ(fixed.ids.size(1), 10);
  auto message = test::message_of<InvalidArgument>([&] { make_token_batch(v, {"ok", ""}, 65); });
  EXPECT_NE(message.find("texts[1]: text"), std::string::npos) << message;
  EXPECT_THROW(make_token_batch(v, {}, 65), InvalidArgument);
}

TEST(Vocabulary, JsonRoundTripAndFile) {
  auto v = Vocabulary::build({"Caf\xC3\xA9 au lait", "caf\xC3\xA9 noir"});
  auto back = Vocabulary::from_json(v.to_json(), "memory");
  EXPECT_EQ(back, v);
  EXPECT_EQ(back.id_of("caf\xC3\xA9"), 3);
  test::ScratchDir dir;
  v.save(dir.file("vocab.json"));
  EXPECT_EQ(Vocabulary::load(dir.file("vocab.json")), v);
  auto missing = test::message_of<IoError>([&] { Vocabulary::load(dir.file("nope.json")); });
  EXPECT_NE(missing.find("nope.json"), std::string::npos);
}

TEST(Vocabulary, BadJsonIsRefusedNamingTheSource) {
  const std::string good = Vocabulary::build(kCaptions).to_json();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::vector<std::string> bad = {
      "not json",
      "[1, 2]",
      replaced("hitmm.text_vocabulary", "something.else"),
      replaced("\"version\": 1", "\"version\": 2"),
      replaced("\"[CLS]\"", "\"[SEP]\""),
      replaced("\"person\"", "\"the\""),     // repeated word
      replaced("\"person\"", "\"Person\""),  // not lower-case
      replaced("\"person\"", "\"two words\""),
      replaced("\"person\"", "7"),
      replaced("\"counts\": [", "\"counts\": [-1, "),
      replaced("\"format\"", "\"extra\": 1, \"format\""),
  };
  for (const auto& text : bad) {
    auto message =
        test::message_of<FormatError>([&] { Vocabulary::from_json(text, "vocab.json"); });
    EXPECT_EQ(message.rfind("vocab.json: ", 0), 0u) << message;
  }
}

}  // namespace
}  // namespace hitmm
