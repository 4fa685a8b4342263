// The WordNet reader on Debian's wordnet-base database: morphy, senses, synsets, and the errors of
// a missing or corrupt database folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hitmm/core/errors.h"
#include "hitmm/text/wordnet.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

using test::expect_error;
using test::ScratchDir;

const WordNet& database() {
  static const auto wn = shared_wordnet(default_wordnet_dir());
  return *wn;
}

bool has_lemma(const std::vector<Lemma>& lemmas, const std::string& lemma, PartOfSpeech pos,
               const std::string& inflection) {
  return std::any_of(lemmas.begin(), lemmas.end(), [&](const Lemma& l) {
    return l.lemma == lemma && l.pos == pos && l.inflection == inflection;
  });
}

TEST(WordNet, MorphyDetachesRegularSuffixes) {
  const auto& wn = database();
  EXPECT_TRUE(has_lemma(wn.morphy("hugging"), "hug", PartOfSpeech::verb, "ing"));
  EXPECT_TRUE(has_lemma(wn.morphy("hugged"), "hug", PartOfSpeech::verb, "ed"));
  EXPECT_TRUE(has_lemma(wn.morphy("hugs"), "hug", PartOfSpeech::verb, "s"));
  EXPECT_TRUE(has_lemma(wn.morphy("clasped"), "clasp", PartOfSpeech::verb, "ed"));
  EXPECT_TRUE(has_lemma(wn.morphy("boxes"), "box", PartOfSpeech::noun, "s"));
  EXPECT_TRUE(has_lemma(wn.morphy("waving"), "wave", PartOfSpeech::verb, "ing"));
  EXPECT_TRUE(has_lemma(wn.morphy("hug"), "hug", PartOfSpeech::verb, ""));
}

TEST(WordNet, MorphyReadsTheExceptionLists) {
  const auto& wn = database();
  EXPECT_TRUE(has_lemma(wn.morphy("strode"), "stride", PartOfSpeech::verb, "ed"));
  EXPECT_TRUE(has_lemma(wn.morphy("men"), "man", PartOfSpeech::noun, "s"));
  EXPECT_TRUE(has_lemma(wn.morphy("held"), "hold", PartOfSpeech::verb, "ed"));
  EXPECT_TRUE(has_lemma(wn.morphy("better"), "good", PartOfSpeech::adjective, "er"));
}

TEST(WordNet, MorphyListsVerbsFirstAndOnlyLemmasOfTheIndex) {
  const auto& wn = database();
  auto lemmas = wn.morphy("embraces");
  ASSERT_FALSE(lemmas.empty());
  EXPECT_EQ(lemmas.front().pos, PartOfSpeech::verb);
  EXPECT_TRUE(has_lemma(lemmas, "embrace", PartOfSpeech::noun, "s"));
  EXPECT_TRUE(wn.morphy("xyzzyq").empty());
  EXPECT_TRUE(wn.morphy("").empty());
  // Nouns in "ss" keep their s: "glass" is not the plural of "glas".
  for (const auto& l : wn.morphy("glass")) EXPECT_EQ(l.lemma, "glass");
}

TEST(WordNet, SensesAndSynsetsHoldTheDatabasesWords) {
  const auto& wn = database();
  auto hug = wn.senses("hug", PartOfSpeech::verb);
  ASSERT_FALSE(hug.synsets.empty());
  EXPECT_GE(hug.n_tagged, 1);
  auto first = wn.synset(hug.synsets[0]);
  EXPECT_EQ(first.id.pos, PartOfSpeech::verb);
  EXPECT_NE(std::find(first.words.begin(), first.words.end(), "hug"), first.words.end());
  EXPECT_NE(std::find(first.words.begin(), first.words.end(), "embrace"), first.words.end());
  // "shove" (verb, first sense) has "push" as a hypernym.
  auto shove = wn.senses("shove", PartOfSpeech::verb);
  ASSERT_FALSE(shove.synsets.empty());
  bool push = false;
  for (const auto& p : wn.synset(shove.synsets[0]).pointers) {
    if (p.symbol != "@") continue;
    const auto words = wn.synset(p.target).words;
    push = push || std::find(words.begin(), words.end(), "push") != words.end();
  }
  EXPECT_TRUE(push);
  EXPECT_EQ(first.lexicographer_file, 35) << "hug, embrace: verb.contact";
  EXPECT_EQ(wn.synset(wn.senses("strike", PartOfSpeech::verb).synsets[1]).lexicographer_file, 37)
      << "strike as affect, impress, move: verb.emotion";
  EXPECT_TRUE(wn.senses("xyzzyq", PartOfSpeech::noun).synsets.empty());
  // The definition is the gloss before its examples.
  EXPECT_EQ(wn.definition(wn.senses("thrice", PartOfSpeech::adverb).synsets.at(0)), "three times");
  EXPECT_EQ(wn.definition(wn.senses("alongside", PartOfSpeech::adverb).synsets.at(0)), "side by side");
}

TEST(WordNet, ASynsetIdOffALineIsAFormatErrorNamingTheFile) {
  const auto& wn = database();
  auto id = wn.senses("hug", PartOfSpeech::verb).synsets[0];
  id.offset += 3;
  expect_error<FormatError>([&] { wn.synset(id); }, {"data.verb", "byte"});
}

TEST(WordNet, SharedLoadsOnceAndTheDefaultFolderIsOverridable) {
  EXPECT_EQ(shared_wordnet(default_wordnet_dir()).get(), shared_wordnet(default_wordnet_dir()).get());
  const char* old = std::getenv("HITMM_WORDNET_DIR");
  const std::string saved = old ? old : "";
  ::setenv("HITMM_WORDNET_DIR", "/some/where", 1);
  EXPECT_EQ(default_wordnet_dir(), "/some/where");
  if (old) {
    ::setenv("HITMM_WORDNET_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("HITMM_WORDNET_DIR");
  }
}

// A copy of the database's files in a scratch folder, to break one of them.
void copy_database(const std::string& to) {
  namespace fs = std::filesystem;
  for (const char* pos : {"noun", "verb", "adj", "adv"}) {
    for (const std::string name : {std::string("index.") + pos, std::string("data.") + pos, std::string(pos) + ".exc"}) {
      fs::copy_file(fs::path(default_wordnet_dir()) / name, fs::path(to) / name, fs::copy_options::overwrite_existing);
    }
  }
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WordNet, AMissingFolderOrFileIsAnIoErrorNamingTheFile) {
  ScratchDir dir;
  expect_error<IoError>([&] { WordNet::load(dir.file("nothing")); }, {"nothing/index.verb"});
  copy_database(dir.file(""));
  std::filesystem::remove(dir.file("data.adv"));
  expect_error<IoError>([&] { WordNet::load(dir.file("")); }, {"data.adv"});
  EXPECT_THROW(shared_wordnet(dir.file("")), IoError);  // not cached: it throws again
  EXPECT_THROW(shared_wordnet(dir.file("")), IoError);
}

TEST(WordNet, ACorruptDataFileIsAFormatErrorNamingIt) {
  ScratchDir dir;
  copy_database(dir.file(""));
  // A line removed from the middle: every later synset is off its offset.
  std::string data = read_all(dir.file("data.verb"));
  const std::size_t middle = data.find('\n', data.size() / 2) + 1;
  data.erase(middle, data.find('\n', middle) + 1 - middle);
  test::write_bytes(dir.file("data.verb"), data);
  expect_error<FormatError>([&] { WordNet::load(dir.file("")); }, {"data.verb", "byte", "not a WordNet data file"});
}

TEST(WordNet, ACorruptIndexIsAFormatErrorNamingIt) {
  ScratchDir dir;
  copy_database(dir.file(""));
  test::write_bytes(dir.file("index.noun"), "zebra n 1 0 1 0 02391049\napple n 1 0 1 0 07739125\n");
  expect_error<FormatError>([&] { WordNet::load(dir.file("")); }, {"index.noun", "out of order"});
  test::write_bytes(dir.file("index.noun"), "<html>not found</html>\n");
  expect_error<FormatError>([&] { WordNet::load(dir.file("")); }, {"index.noun", "line 1"});
  test::write_bytes(dir.file("index.noun"), "");
  expect_error<FormatError>([&] { WordNet::load(dir.file("")); }, {"index.noun", "no index entry"});
}

}  // namespace
}  // namespace hitmm
