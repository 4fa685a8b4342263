// The lexical front end against the bundled model's vocabulary and Debian's WordNet: the issue's
// phrasings map onto the words the model was trained with; stop words and known words pass; words
// WordNet cannot relate stay unknown; the same inputs give the same reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "hitmm/core/errors.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/text/caption_tokenizer.h"
#include "hitmm/text/lexical_front_end.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

const Vocabulary& bundled_vocabulary() {
  static const Vocabulary v =
      BuiltinTextEncoder::load(std::string(HITMM_DEFAULT_MODEL_DIR) + "/text_encoder.pt").vocabulary();
  return v;
}

std::shared_ptr<const WordNet> wordnet() { return shared_wordnet(default_wordnet_dir()); }

const LexicalFrontEnd& bundled() {
  static const LexicalFrontEnd front_end(bundled_vocabulary(), wordnet());
  return front_end;
}

std::string mapped(const PromptReading& r, const std::string& word) {
  for (const auto& m : r.mappings) {
    if (m.word == word) return m.as;
  }
  return "";
}

bool listed_unknown(const PromptReading& r, const std::string& word) {
  return std::find(r.unknown.begin(), r.unknown.end(), word) != r.unknown.end();
}

TEST(LexicalFrontEnd, TheBundledVocabularyLacksTheIssuesWords) {
  const auto& v = bundled_vocabulary();
  for (const char* word : {"clasp", "shove", "stride", "embrace"}) EXPECT_FALSE(v.contains(word)) << word;
  for (const char* word : {"hold", "shake", "push", "walk", "hug"}) EXPECT_TRUE(v.contains(word)) << word;
}

TEST(LexicalFrontEnd, ClaspRightHandsReadsAsAHandshakeWord) {
  auto r = bundled().read("They meet and clasp right hands.");
  const std::set<std::string> handshake = {"hold", "holds", "shake", "shakes", "grasps", "handshake"};
  EXPECT_TRUE(handshake.count(mapped(r, "clasp"))) << r.describe();
  EXPECT_EQ(r.mappings.size(), 1u) << r.describe();
  EXPECT_TRUE(r.unknown.empty()) << r.describe();
  EXPECT_EQ(r.text, "they meet and " + mapped(r, "clasp") + " right hands");
}

TEST(LexicalFrontEnd, ShoveReadsAsAPushWord) {
  auto r = bundled().read("He gives the other person a hard shove.");
  const std::set<std::string> push = {"push", "pushes", "shoves"};  // the push kind's captions say all
  EXPECT_TRUE(push.count(mapped(r, "shove"))) << r.describe();
  auto nudge = bundled().read("she nudges him");
  EXPECT_EQ(mapped(nudge, "nudges"), "pushes") << nudge.describe();
}

// A verb's senses of what bodies do come before its other readings: "strikes" reaches "moves" at
// once through its emotion sense (affect, impress, move) but reads as a blow.
TEST(LexicalFrontEnd, AVerbReadsByItsBodilySenseFirst) {
  ASSERT_TRUE(bundled_vocabulary().contains("moves") && bundled_vocabulary().contains("hits"));
  auto r = bundled().read("he strikes the other person");
  EXPECT_EQ(mapped(r, "strikes"), "hits") << r.describe();
}

TEST(LexicalFrontEnd, AfterAnArticleAWordIsReadAsNoVerb) {
  ASSERT_FALSE(bundled_vocabulary().contains("single"));
  EXPECT_EQ(bundled().map_word("single"), "hits") << "as a verb: the baseball single";
  auto r = bundled().read("they give each other a single high five");
  EXPECT_TRUE(listed_unknown(r, "single")) << r.describe();
  // "other" may precede a verb: an unknown word after it keeps its verb reading.
  ASSERT_FALSE(bundled_vocabulary().contains("embraces"));
  auto other = bundled().read("one person waves and the other embraces him");
  EXPECT_EQ(mapped(other, "embraces"), bundled().map_word("embraces")) << other.describe();
  EXPECT_NE(bundled().map_word("embraces", false, true), bundled().map_word("embraces"))
      << "after an article the noun reading is searched";
}

// A narrower word is another kind, not the word said: "clasped" (hold firmly) reads as a word for
// holding even where the vocabulary has only another inflection of it, not as "hugged" (a hug is
// one kind of clasp in WordNet).
TEST(LexicalFrontEnd, AWordIsNotReadAsANarrowerKindOfIt) {
  ASSERT_TRUE(bundled_vocabulary().contains("hugged"));
  ASSERT_FALSE(bundled_vocabulary().contains("held"));
  auto r = bundled().read("a woman has a hand clasped by a man");
  const std::set<std::string> holding = {"hold", "holds", "holding"};
  EXPECT_TRUE(holding.count(mapped(r, "clasped"))) << r.describe();
  LexicalOptions wide;
  wide.max_cost = 4;
  const LexicalFrontEnd far(bundled_vocabulary(), wordnet(), wide);
  EXPECT_EQ(far.map_word("clasped"), bundled().map_word("clasped")) << "a wider search finds the holding word first";
}

TEST(LexicalFrontEnd, StrideReadsAsWalk) {
  auto r = bundled().read("Two people stride toward each other");
  EXPECT_EQ(mapped(r, "stride"), "walk") << r.describe();
  auto past = bundled().read("they strode away");
  EXPECT_TRUE(mapped(past, "strode") == "walks" || mapped(past, "strode") == "walk") << past.describe();
}

TEST(LexicalFrontEnd, EmbraceReadsAsHugWhenTheModelLacksIt) {
  EXPECT_FALSE(bundled_vocabulary().contains("embrace"));  // held out of the training captions
  auto kept = bundled().read("Two old friends hug warmly.");
  EXPECT_TRUE(kept.mappings.empty()) << kept.describe();  // a word the model knows is kept
  auto r = bundled().read("Two old friends embrace warmly.");
  EXPECT_EQ(mapped(r, "embrace"), "hug") << r.describe();
  EXPECT_EQ(r.text, "two old friends hug warmly");
  EXPECT_EQ(r.unknown, std::vector<std::string>{"old"});
  EXPECT_EQ(r.describe(), "\"two old friends hug warmly\" (embrace -> hug; unknown: old)");
}

TEST(LexicalFrontEnd, LemmatisationComesFirst) {
  auto r = bundled().read("hugging and kicking and dances and punching");
  EXPECT_EQ(mapped(r, "hugging"), "hug");
  EXPECT_EQ(mapped(r, "kicking"), "kick");
  EXPECT_EQ(mapped(r, "dances"), "dance");
  EXPECT_EQ(mapped(r, "punching"), "punch");
}

TEST(LexicalFrontEnd, KnownWordsPassUnchanged) {
  const std::string caption = "One person extends the right hand, and the other holds it and shakes it.";
  auto r = bundled().read(caption);
  EXPECT_FALSE(r.changed()) << r.describe();
  std::string words;
  for (const auto& w : split_words(caption)) words += (words.empty() ? "" : " ") + w;
  EXPECT_EQ(r.text, words);
  EXPECT_EQ(r.describe(), "\"" + words + "\"");
}

TEST(LexicalFrontEnd, StopWordsAreNeverMappedNorTargets) {
  // "he", "she", "his" are WordNet nouns (helium, ...), "inch" has "in" as a synonym.
  auto r = bundled().read("he and she move his arm an inch");
  EXPECT_EQ(mapped(r, "he"), "");
  EXPECT_EQ(mapped(r, "she"), "");
  EXPECT_EQ(mapped(r, "his"), "");
  EXPECT_NE(mapped(r, "inch"), "in") << r.describe();
  for (const char* w : {"he", "his"}) {  // kept as they are: known, or else unknown
    EXPECT_TRUE(bundled_vocabulary().contains(w) || listed_unknown(r, w)) << w << ": " << r.describe();
  }
  for (const auto& m : r.mappings) EXPECT_NE(m.as, "in") << r.describe();
  EXPECT_EQ(bundled().map_word("the"), "the");
  EXPECT_EQ(bundled().map_word("whom"), "whom");  // a stop word the vocabulary lacks: not mapped
}

// A noun for a kind of person the model never saw, after a determiner or a number, reads as its
// word for a person, of the same number; the same word read as a verb (no determiner before it)
// does not, nor does a noun that is not a person.
TEST(LexicalFrontEnd, AKindOfPersonAfterADeterminerReadsAsPerson) {
  for (const char* word : {"neighbor", "dancers", "guests", "escort", "escorts", "xylophone", "lash"}) {
    ASSERT_FALSE(bundled_vocabulary().contains(word)) << word;
  }
  auto r = bundled().read("The neighbor waves to his escort.");
  EXPECT_EQ(mapped(r, "neighbor"), "person") << r.describe();
  EXPECT_EQ(mapped(r, "escort"), "person") << r.describe();
  auto plural = bundled().read("Two dancers bow, then the guests wave.");
  EXPECT_EQ(mapped(plural, "dancers"), "people") << plural.describe();
  EXPECT_EQ(mapped(plural, "guests"), "people") << plural.describe();
  auto verb = bundled().read("she escorts him");
  EXPECT_NE(mapped(verb, "escorts"), "person") << verb.describe();
  auto thing = bundled().read("a xylophone and the lash");
  EXPECT_NE(mapped(thing, "xylophone"), "person") << thing.describe();
  EXPECT_NE(mapped(thing, "lash"), "person") << thing.describe();
  EXPECT_NE(bundled().map_word("escort"), "person");  // no determiner given: its verb senses first
  EXPECT_EQ(bundled().map_word("escort", true), "person");
  auto boy = bundled().read("the boy waves");  // a nearer noun for a person than "person"
  EXPECT_NE(mapped(boy, "boy"), "person") << boy.describe();
  EXPECT_FALSE(mapped(boy, "boy").empty()) << boy.describe();
}

// An adverb of manner the graph search cannot place reads as the vocabulary's adverb derived from
// an adjective of the same cluster; a rare sense does not lead it astray, and a word that is an
// adjective too ("big") is no target.
TEST(LexicalFrontEnd, AnAdverbReadsAsTheAdverbOfItsAdjectivesCluster) {
  for (const char* word : {"lazily", "leisurely", "speedily", "hurriedly", "loudly", "proudly"}) {
    ASSERT_FALSE(bundled_vocabulary().contains(word)) << word;
  }
  auto r = bundled().read("they walk lazily, then leisurely, then speedily and hurriedly");
  EXPECT_EQ(mapped(r, "lazily"), "slowly") << r.describe();
  EXPECT_EQ(mapped(r, "leisurely"), "slowly") << r.describe();
  EXPECT_EQ(mapped(r, "speedily"), "quickly") << r.describe();
  EXPECT_EQ(mapped(r, "hurriedly"), "quickly") << r.describe();
  auto astray = bundled().read("they wave loudly and proudly");
  EXPECT_TRUE(mapped(astray, "loudly").empty()) << astray.describe();  // not "reluctantly" by "obstreperously"
  EXPECT_NE(mapped(astray, "proudly"), "big") << astray.describe();
}

// An adverb no search places reads as its definition when the vocabulary has all its words.
TEST(LexicalFrontEnd, AnAdverbReadsAsItsShortDefinition) {
  const auto& v = bundled_vocabulary();
  for (const char* word : {"thrice", "alongside", "simultaneously"}) ASSERT_FALSE(v.contains(word)) << word;
  for (const char* word : {"three", "times", "side", "by"}) ASSERT_TRUE(v.contains(word)) << word;
  auto r = bundled().read("They walk alongside each other and wave thrice.");
  EXPECT_EQ(mapped(r, "alongside"), "side by side") << r.describe();
  EXPECT_EQ(mapped(r, "thrice"), "three times") << r.describe();
  EXPECT_TRUE(r.unknown.empty()) << r.describe();
  EXPECT_EQ(r.text, "they walk side by side each other and wave three times");
  // "at the same instant": the vocabulary lacks "instant", so the word stays unknown.
  ASSERT_FALSE(v.contains("instant"));
  auto s = bundled().read("they bow simultaneously");
  EXPECT_TRUE(listed_unknown(s, "simultaneously")) << s.describe();
}

TEST(LexicalFrontEnd, UnrelatedWordsStayUnknown) {
  auto r = bundled().read("xyzzy blorp sadly, old.");
  EXPECT_TRUE(r.mappings.empty()) << r.describe();
  EXPECT_EQ(r.unknown, (std::vector<std::string>{"xyzzy", "blorp", "sadly", "old"}));
  EXPECT_EQ(bundled().map_word("xyzzy"), "");
  // Each word listed once, in the order of the text.
  auto twice = bundled().read("old clasp old clasp");
  EXPECT_EQ(twice.unknown, std::vector<std::string>{"old"});
  EXPECT_EQ(twice.mappings.size(), 1u);
}

TEST(LexicalFrontEnd, ACostOfZeroKeepsOnlySynonymsAndLemmas) {
  LexicalOptions options;
  options.max_cost = 0;
  const LexicalFrontEnd strict(bundled_vocabulary(), wordnet(), options);
  auto r = strict.read("they stride and nudge and hugging");
  EXPECT_EQ(mapped(r, "hugging"), "hug");
  EXPECT_EQ(mapped(r, "nudge"), "");  // push is its hypernym: one edge away
  EXPECT_TRUE(listed_unknown(r, "nudge"));
  options.max_cost = 5;
  test::expect_error<InvalidArgument>([&] { LexicalFrontEnd(bundled_vocabulary(), wordnet(), options); },
                                      {"max_cost", "[0, 4]"});
}

TEST(LexicalFrontEnd, TheSameInputsGiveTheSameReading) {
  const std::vector<std::string> prompts = {"They meet and clasp right hands.", "Two old friends embrace warmly.",
                                            "He gives the other person a hard shove.", "a man and a woman chat",
                                            "they waltz, then one salutes the other", "she tackles him and wrestles"};
  const LexicalFrontEnd again(bundled_vocabulary(), shared_wordnet(default_wordnet_dir()));
  const LexicalFrontEnd fresh(bundled_vocabulary(),
                              std::make_shared<const WordNet>(WordNet::load(default_wordnet_dir())));
  for (const auto& p : prompts) {
    const auto a = bundled().read(p), b = again.read(p), c = fresh.read(p);
    EXPECT_EQ(a.describe(), b.describe());
    EXPECT_EQ(a.describe(), c.describe());
  }
}

TEST(LexicalFrontEnd, ReadVerbatimListsTheUnknownWords) {
  auto r = read_verbatim(bundled_vocabulary(), "They meet and clasp right hands.");
  EXPECT_TRUE(r.mappings.empty());
  EXPECT_EQ(r.unknown, std::vector<std::string>{"clasp"});
  EXPECT_EQ(r.text, "they meet and clasp right hands");
  EXPECT_EQ(r.describe(), "\"they meet and clasp right hands\" (unknown: clasp)");
}

TEST(LexicalFrontEnd, RefusedCaptionsAreInvalidArguments) {
  test::expect_error<InvalidArgument>([] { bundled().read(""); }, {"text"});
  test::expect_error<InvalidArgument>([] { bundled().read("...!"); }, {"text", "no words"});
  test::expect_error<InvalidArgument>([] { read_verbatim(bundled_vocabulary(), std::string(600, 'a')); }, {"text"});
  test::expect_error<InvalidArgument>([] { LexicalFrontEnd(bundled_vocabulary(), nullptr); }, {"WordNet"});
}

}  // namespace
}  // namespace hitmm
