// A reader of the WordNet 3 database files (Debian's wordnet-base, /usr/share/wordnet):
//
//   dir/index.{noun,verb,adj,adv}  lemma -> its synsets, most frequent sense first (sorted lines)
//   dir/data.{noun,verb,adj,adv}   synset at a byte offset -> its words and pointers
//   dir/{noun,verb,adj,adv}.exc    irregular forms -> lemmas ("strode" -> stride, "men" -> man)
//
//   auto wn = hitmm::WordNet::load("/usr/share/wordnet");      // reads the 12 files, checks them
//   for (auto& l : wn.morphy("hugging")) ...                    // {"hug", verb, "ing"}, ...
//   for (auto id : wn.senses("hug", PartOfSpeech::verb)) wn.synset(id).words ...
//
// Loading reads every file into memory and checks it: an index's entry lines sorted, each data
// line starting with its own byte offset. Lookups then search the index lines (binary search) and
// parse a synset's line on demand, so a loaded WordNet is immutable and safe to share across
// threads. Errors: IoError naming the file that cannot be read; FormatError naming the file (and
// the line or byte offset) that is not a WordNet file.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace hitmm {

enum class PartOfSpeech { verb = 0, noun = 1, adjective = 2, adverb = 3 };  // search order
constexpr int n_parts_of_speech = 4;
const char* part_of_speech_name(PartOfSpeech pos);  // "verb", "noun", "adj", "adv"

struct SynsetId {
  PartOfSpeech pos = PartOfSpeech::noun;
  uint32_t offset = 0;  // byte offset of the synset's line in data.<pos>
};
inline bool operator==(SynsetId a, SynsetId b) { return a.pos == b.pos && a.offset == b.offset; }
struct SynsetIdHash {
  std::size_t operator()(SynsetId id) const {
    return (static_cast<std::size_t>(id.offset) << 2) | static_cast<std::size_t>(id.pos);
  }
};

struct WordNetPointer {
  std::string symbol;  // "@" hypernym, "~" hyponym, "+" derivationally related, "$" verb group, ...
  SynsetId target;
};

struct Synset {
  SynsetId id;
  int64_t lexicographer_file = -1;  // e.g. 35 verb.contact, 38 verb.motion, 37 verb.emotion (lexnames(5WN))
  std::vector<std::string> words;  // as written in the database (case kept, '_' between words)
  std::vector<WordNetPointer> pointers;
};

// One reading of a word form: its lemma, part of speech and inflection.
struct Lemma {
  std::string lemma;
  PartOfSpeech pos = PartOfSpeech::noun;
  std::string inflection;  // "" (the lemma itself), "s", "ed", "ing", "er" or "est"
};

struct LemmaSenses {
  std::vector<SynsetId> synsets;  // most frequent sense first
  int64_t n_tagged = 0;           // how many of the first synsets were seen in the tagged corpus
};

class WordNet {
 public:
  // IoError / FormatError naming the file at fault.
  static WordNet load(const std::string& dir);

  const std::string& dir() const { return dir_; }

  // Morphy: the lemmas a lower-case word form can have, verbs first, then nouns, adjectives,
  // adverbs: the form itself when it is a lemma, its irregular forms (*.exc), then the regular
  // suffix rules ("hugging" -> hug, "clasped" -> clasp, "boxes" -> box). Only lemmas in the index.
  std::vector<Lemma> morphy(const std::string& word) const;

  // The senses of a lemma (empty when the index lacks it). FormatError naming the index file when
  // its line is malformed.
  LemmaSenses senses(const std::string& lemma, PartOfSpeech pos) const;

  // The synset at id; FormatError naming the data file when there is no synset line there.
  Synset synset(SynsetId id) const;
  // Its gloss before the examples ("side by side": alongside, adverb), "" when it has none; the
  // same errors as synset(). Read on demand: the graph search does not need it.
  std::string definition(SynsetId id) const;

 private:
  struct Index {
    std::string path;
    std::string bytes;
    std::vector<uint32_t> lines;  // offsets of the entry lines (the licence lines skipped)
  };
  struct Data {
    std::string path;
    std::string bytes;
  };

  bool in_index(const std::string& lemma, PartOfSpeech pos) const;
  int64_t find_line(const Index& index, const std::string& lemma) const;  // -1 when absent

  std::string dir_;
  std::array<Index, n_parts_of_speech> index_;
  std::array<Data, n_parts_of_speech> data_;
  std::array<std::unordered_map<std::string, std::vector<std::string>>, n_parts_of_speech> exceptions_;
};

// $HITMM_WORDNET_DIR when set, else /usr/share/wordnet.
std::string default_wordnet_dir();

// The database of dir loaded once per process and shared (thread-safe); a failed load is not
// cached, so it is retried (and throws again) on the next call.
std::shared_ptr<const WordNet> shared_wordnet(const std::string& dir);

}  // namespace hitmm
