#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/text/caption_tokenizer.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

using Words = std::vector<std::string>;

TEST(TextTokenizer, LowerCasesAndSplitsOnWhitespace) {
  EXPECT_EQ(tokenize_caption("One Person  WAVES\tat\nthe other"),
            (Words{"one", "person", "waves", "at", "the", "other"}));
}

TEST(TextTokenizer, DropsPunctuationAndSplitsOnIt) {
  EXPECT_EQ(tokenize_caption("One person waves; the other waves back!"),
            (Words{"one", "person", "waves", "the", "other", "waves", "back"}));
  EXPECT_EQ(tokenize_caption("The person's high-five... (twice)"),
            (Words{"the", "person", "s", "high", "five", "twice"}));
  EXPECT_EQ(
      tokenize_caption("\xE2\x80\x9CHello\xE2\x80\x9D \xE2\x80\x94 said she"),  // “Hello” — said
      (Words{"hello", "said", "she"}));
  EXPECT_EQ(tokenize_caption("\xC2\xBFQu\xC3\xA9?"), (Words{"qu\xC3\xA9"}));  // ¿Qué?
}

TEST(TextTokenizer, KeepsDigitsAndUnicodeLettersAndLowerCasesThem) {
  EXPECT_EQ(tokenize_caption("Step 2 steps"), (Words{"step", "2", "steps"}));
  EXPECT_EQ(tokenize_caption("CAF\xC3\x89 na\xC3\xAFve"),                          // CAFÉ naïve
            (Words{"caf\xC3\xA9", "na\xC3\xAFve"}));                               // café naïve
  EXPECT_EQ(tokenize_caption("\xD0\x9F\xD0\xA0\xD0\x98\xD0\x92\xD0\x95\xD0\xA2"),  // ПРИВЕТ
            (Words{"\xD0\xBF\xD1\x80\xD0\xB8\xD0\xB2\xD0\xB5\xD1\x82"}));          // привет
  EXPECT_EQ(
      tokenize_caption("\xCE\x9A\xCE\xB1\xCE\xBB\xCE\xB7\xCE\xBC\xCE\xAD\xCF\x81\xCE\xB1"),
      (Words{"\xCE\xBA\xCE\xB1\xCE\xBB\xCE\xB7\xCE\xBC\xCE\xAD\xCF\x81\xCE\xB1"}));  // καλημέρα
  EXPECT_EQ(tokenize_caption("\xC5\x81\xC3\xB3\xC5\xBA"),  // Łóź -> łóź
            (Words{"\xC5\x82\xC3\xB3\xC5\xBA"}));
  EXPECT_EQ(tokenize_caption("\xE6\x97\xA5\xE6\x9C\xAC\xE3\x80\x82"),  // 日本。
            (Words{"\xE6\x97\xA5\xE6\x9C\xAC"}));
  EXPECT_EQ(tokenize_caption("a\xC2\xA0"
                             "b\xE3\x80\x80"
                             "c"),
            (Words{"a", "b", "c"}));  // NBSP, ideographic space
}

TEST(TextTokenizer, RefusesInvalidUtf8NamingTheField) {
  const std::vector<std::string> invalid = {
      "caf\xC3",           // truncated sequence
      "\xC0\xAF",          // overlong '/'
      "\xED\xA0\x80",      // surrogate U+D800
      "\xF4\x90\x80\x80",  // above U+10FFFF
      "a\x80 b",           // lone continuation byte
      "\xFF",              // never valid
  };
  for (const auto& text : invalid) {
    EXPECT_FALSE(is_valid_utf8(text));
    auto message = test::message_of<InvalidArgument>([&] { tokenize_caption(text); });
    EXPECT_NE(message.find("text"), std::string::npos) << message;
    EXPECT_NE(message.find("UTF-8 is required"), std::string::npos) << message;
    EXPECT_THROW(split_words(text), InvalidArgument);
  }
  EXPECT_TRUE(is_valid_utf8("\xF0\x9F\x98\x80 ok"));  // 4-byte emoji
}

TEST(TextTokenizer, RefusesEmptyAndTooLongCaptionsWithTheAllowedRange) {
  auto empty = test::message_of<InvalidArgument>([] { tokenize_caption(""); });
  EXPECT_NE(empty.find("text"), std::string::npos);
  EXPECT_NE(empty.find("512"), std::string::npos);
  auto no_words = test::message_of<InvalidArgument>([] { tokenize_caption(" ,.; !"); });
  EXPECT_NE(no_words.find("no words"), std::string::npos);

  std::string long_bytes(kMaxCaptionBytes + 1, 'a');
  auto bytes = test::message_of<InvalidArgument>([&] { tokenize_caption(long_bytes); });
  EXPECT_NE(bytes.find("text: 513 bytes is outside the allowed range [1, 512]"), std::string::npos)
      << bytes;
  EXPECT_NO_THROW(tokenize_caption(std::string(kMaxCaptionBytes, 'a')));

  std::string many;
  for (std::size_t i = 0; i < kMaxCaptionWords + 1; ++i) many += "w ";
  auto words = test::message_of<InvalidArgument>([&] { tokenize_caption(many); });
  EXPECT_NE(words.find("text: 65 words is outside the allowed range [1, 64]"), std::string::npos)
      << words;
  many.resize(many.size() - 2);
  EXPECT_EQ(tokenize_caption(many).size(), kMaxCaptionWords);
  EXPECT_THROW(check_caption(""), InvalidArgument);

  EXPECT_EQ(split_words(std::string(2000, 'x') + " y").size(), 2u);  // no limits when counting
  EXPECT_TRUE(split_words("").empty());
}

}  // namespace
}  // namespace hitmm
