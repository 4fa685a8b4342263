// Word vocabulary of the caption tokenizer: words <-> int64 ids.
//
//   captions --split_words--> counts --build(min_count, max_words)--> Vocabulary
//   caption  --encode(text, max_tokens)--> [CLS] w1 w2 ... (ids), n_unknown
//
// Ids: [PAD] = 0, [UNK] = 1, [CLS] = 2, then the words by count (descending), ties broken by
// byte-wise alphabetical order, so the same captions always give the same ids.
// encode() starts every caption with [CLS]; a word not in the vocabulary becomes [UNK] and is
// counted in n_unknown, so a caller can warn when a caption has only unknown words.
//
// JSON (to_json / from_json, save / load):
//   {"format": "hitmm.text_vocabulary", "version": 1, "special_tokens": ["[PAD]", "[UNK]",
//   "[CLS]"],
//    "words": ["the", "person", ...], "counts": [1234, 987, ...]}
// word i has id 3 + i; counts are the training counts (kept for inspection and rebuilding).
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace hitmm {

constexpr int64_t kPadId = 0;
constexpr int64_t kUnkId = 1;
constexpr int64_t kClsId = 2;
constexpr int64_t kNumSpecialTokens = 3;
constexpr int64_t kMaxTokensLimit = 4096;  // largest max_tokens any encoder may ask for

struct VocabularyOptions {
  int64_t min_count = 1;  // a word seen fewer times than this is left out (>= 1)
  int64_t max_words = 0;  // keep at most this many words (0: no limit), the most frequent ones

  void validate() const;  // InvalidArgument naming the field and its allowed range
};

struct EncodedCaption {
  std::vector<int64_t> ids;  // [CLS] then one id per word, at most max_tokens ids
  int64_t n_words = 0;       // words in the caption (before truncation)
  int64_t n_unknown = 0;     // of the kept words, how many became [UNK]
  int64_t n_truncated = 0;   // words dropped because max_tokens was reached

  bool only_unknown() const { return n_words > 0 && n_unknown == n_words; }
};

class Vocabulary {
 public:
  static constexpr const char* kFormat = "hitmm.text_vocabulary";
  static constexpr int kVersion = 1;

  Vocabulary();  // only the special tokens

  // Counts the words of every caption (split_words: UTF-8 required, no length limit; an
  // invalid caption is an InvalidArgument naming "captions[i]").
  static Vocabulary build(const std::vector<std::string>& captions,
                          const VocabularyOptions& options = {});

  int64_t size() const { return static_cast<int64_t>(words_.size()); }  // including specials
  int64_t id_of(const std::string& word) const;                         // kUnkId when absent
  bool contains(const std::string& word) const { return index_.count(word) > 0; }
  const std::string& word_of(int64_t id) const;  // InvalidArgument outside [0, size())
  int64_t count_of(int64_t id) const;            // 0 for the special tokens
  const std::vector<std::string>& words() const { return words_; }  // by id, specials first

  // The caption checked and tokenised (tokenize_caption: InvalidArgument naming "text"), then
  // [CLS] + word ids, truncated to max_tokens ids (max_tokens in [2, kMaxTokensLimit], else
  // InvalidArgument naming "max_tokens").
  EncodedCaption encode(const std::string& text, int64_t max_tokens) const;

  std::string to_json() const;
  // FormatError naming source_name on anything that is not this format and version.
  static Vocabulary from_json(const std::string& text, const std::string& source_name);

  void save(const std::string& path) const;         // atomic write; IoError naming the path
  static Vocabulary load(const std::string& path);  // IoError / FormatError naming the path

 private:
  void add(const std::string& word, int64_t count);

  std::vector<std::string> words_;
  std::vector<int64_t> counts_;
  std::unordered_map<std::string, int64_t> index_;
};

bool operator==(const Vocabulary& a, const Vocabulary& b);
inline bool operator!=(const Vocabulary& a, const Vocabulary& b) { return !(a == b); }

}  // namespace hitmm
