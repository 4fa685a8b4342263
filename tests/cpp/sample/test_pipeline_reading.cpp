// How the Pipeline reads its text: WordNet maps the words the model lacks, the reading is returned
// and kept on the interaction, the switch turns it off, and a missing or corrupt database only
// warns (the model keeps working on the words it knows).
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hitmm/core/errors.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/text/lexical_front_end.h"
#include "hitmm/text/wordnet.h"
#include "tiny_model.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

// The tiny model's vocabulary: one person waves and the other waves back / two people shake hands
// / a person pushes the other.
const std::string& tiny_dir() {
  static const std::string dir = test::make_tiny_model("reading");
  return dir;
}

GenerateOptions prompt(const std::string& text, bool wordnet = true) {
  GenerateOptions o;
  o.text = text;
  o.frames = 21;
  o.seed = 5;
  o.wordnet = wordnet;
  o.sampling.iterations = 3;
  return o;
}

// Sets HITMM_WORDNET_DIR for one scope.
class WordNetDir {
 public:
  explicit WordNetDir(const std::string& dir) {
    const char* old = std::getenv("HITMM_WORDNET_DIR");
    had_ = old != nullptr;
    if (had_) old_ = old;
    ::setenv("HITMM_WORDNET_DIR", dir.c_str(), 1);
  }
  ~WordNetDir() {
    if (had_) {
      ::setenv("HITMM_WORDNET_DIR", old_.c_str(), 1);
    } else {
      ::unsetenv("HITMM_WORDNET_DIR");
    }
  }

 private:
  bool had_ = false;
  std::string old_;
};

bool mentions(const std::vector<std::string>& warnings, const std::string& part) {
  for (const auto& w : warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(PipelineReading, AnUnknownWordIsReadAsTheVocabularysAndGeneratesAsIt) {
  const auto pipeline = Pipeline::load(tiny_dir());
  auto r = pipeline.generate(prompt("A person shoves the other."));
  ASSERT_EQ(r.reading.mappings.size(), 1u) << r.reading.describe();
  EXPECT_EQ(r.reading.mappings[0].word, "shoves");
  EXPECT_EQ(r.reading.mappings[0].as, "pushes");
  EXPECT_EQ(r.reading.text, "a person pushes the other");
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.interactions.size(), 1u);
  EXPECT_EQ(r.interactions[0].text, "A person shoves the other.");
  EXPECT_EQ(r.interactions[0].reading, "\"a person pushes the other\" (shoves -> pushes)");
  // The model is given the vocabulary's word: the same motion as the prompt written with it.
  auto direct = pipeline.generate(prompt("a person pushes the other"));
  EXPECT_FALSE(direct.reading.changed());
  EXPECT_EQ(direct.interactions[0].reading, "");
  EXPECT_TRUE(torch::equal(r.interactions[0].joints, direct.interactions[0].joints));
}

TEST(PipelineReading, WithoutWordNetTheWordStaysUnknown) {
  const auto pipeline = Pipeline::load(tiny_dir());
  auto off = pipeline.generate(prompt("A person shoves the other.", false));
  EXPECT_TRUE(off.reading.mappings.empty());
  EXPECT_EQ(off.reading.unknown, std::vector<std::string>{"shoves"});
  EXPECT_EQ(off.interactions[0].reading, "\"a person shoves the other\" (unknown: shoves)");
  auto on = pipeline.generate(prompt("A person shoves the other."));
  EXPECT_FALSE(torch::equal(off.interactions[0].joints, on.interactions[0].joints));
  std::vector<std::string> warnings;
  EXPECT_EQ(pipeline.read("two people shove", false, warnings).unknown, std::vector<std::string>{"shove"});
  EXPECT_TRUE(warnings.empty());
}

TEST(PipelineReading, EditReadsItsTextToo) {
  const auto pipeline = Pipeline::load(tiny_dir());
  auto source = pipeline.generate(prompt("two people shake hands")).interactions[0];
  EditOptions e;
  e.text = "one person shoves the other";
  e.start = 5;
  e.end = 15;
  e.seed = 2;
  e.sampling.iterations = 3;
  auto r = pipeline.edit(source, e);
  EXPECT_EQ(r.reading.text, "one person pushes the other");
  EXPECT_EQ(r.interactions[0].reading, r.reading.describe());
  e.wordnet = false;
  EXPECT_EQ(pipeline.edit(source, e).reading.unknown, std::vector<std::string>{"shoves"});
}

TEST(PipelineReading, AMissingDatabaseWarnsNamingTheFileAndKnownWordsStillWork) {
  const WordNetDir missing("/nonexistent/wordnet");
  const auto pipeline = Pipeline::load(tiny_dir());
  auto r = pipeline.generate(prompt("A person shoves the other."));
  EXPECT_TRUE(mentions(r.warnings, "/nonexistent/wordnet/index.verb")) << r.warnings.at(0);
  EXPECT_TRUE(mentions(r.warnings, "WordNet front end off"));
  EXPECT_EQ(r.reading.unknown, std::vector<std::string>{"shoves"});
  ASSERT_EQ(r.interactions.size(), 1u);
  // Known words: the same motion as without the front end.
  auto known = pipeline.generate(prompt("two people shake hands"));
  auto plain = pipeline.generate(prompt("two people shake hands", false));
  EXPECT_TRUE(torch::equal(known.interactions[0].joints, plain.interactions[0].joints));
  EXPECT_TRUE(plain.warnings.empty());  // the switch off: nothing to load, nothing to warn
}

TEST(PipelineReading, ACorruptDatabaseWarnsNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("hitmm_corrupt_wordnet_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* pos : {"noun", "verb", "adj", "adv"}) {
    for (const std::string name : {std::string("index.") + pos, std::string("data.") + pos, std::string(pos) + ".exc"}) {
      fs::copy_file(fs::path(default_wordnet_dir()) / name, dir / name, fs::copy_options::overwrite_existing);
    }
  }
  {
    std::ofstream garbage(dir / "data.noun", std::ios::binary | std::ios::trunc);
    garbage << "<html>404 not found</html>\n";
  }
  {
    const WordNetDir corrupt(dir.string());
    const auto pipeline = Pipeline::load(tiny_dir());
    auto r = pipeline.generate(prompt("A person shoves the other."));
    EXPECT_TRUE(mentions(r.warnings, (dir / "data.noun").string())) << r.warnings.at(0);
    EXPECT_EQ(r.reading.unknown, std::vector<std::string>{"shoves"});
    EXPECT_EQ(r.interactions.size(), 1u);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hitmm
