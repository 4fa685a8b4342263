#include "hitmm/text/vocabulary.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "hitmm/core/errors.h"
#include "hitmm/text/caption_tokenizer.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/utf8.h"

namespace hitmm {

namespace {

using Json = nlohmann::json;

const std::vector<std::string>& special_tokens() {
  static const std::vector<std::string> tokens = {"[PAD]", "[UNK]", "[CLS]"};
  return tokens;
}

}  // namespace

void VocabularyOptions::validate() const {
  if (min_count < 1) {
    throw InvalidArgument("vocabulary options: min_count = " + std::to_string(min_count) +
                          " is outside the allowed range [1, inf)");
  }
  if (max_words < 0) {
    throw InvalidArgument("vocabulary options: max_words = " + std::to_string(max_words) +
                          " is outside the allowed range [0, inf) (0: no limit)");
  }
}

Vocabulary::Vocabulary() {
  for (const auto& token : special_tokens()) add(token, 0);
}

void Vocabulary::add(const std::string& word, int64_t count) {
  index_.emplace(word, static_cast<int64_t>(words_.size()));
  words_.push_back(word);
  counts_.push_back(count);
}

Vocabulary Vocabulary::build(const std::vector<std::string>& captions,
                             const VocabularyOptions& options) {
  options.validate();
  std::unordered_map<std::string, int64_t> counts;
  for (std::size_t i = 0; i < captions.size(); ++i) {
    std::vector<std::string> words;
    try {
      words = split_words(captions[i]);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("captions[" + std::to_string(i) + "]: " + e.what());
    }
    for (auto& word : words) ++counts[word];
  }
  std::vector<std::pair<std::string, int64_t>> kept;
  for (auto& [word, count] : counts) {
    if (count >= options.min_count) kept.emplace_back(word, count);
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (options.max_words > 0 && static_cast<int64_t>(kept.size()) > options.max_words) {
    kept.resize(static_cast<std::size_t>(options.max_words));
  }
  Vocabulary vocabulary;
  for (auto& [word, count] : kept) vocabulary.add(word, count);
  return vocabulary;
}

int64_t Vocabulary::id_of(const std::string& word) const {
  auto it = index_.find(word);
  if (it == index_.end() || it->second < kNumSpecialTokens) return kUnkId;
  return it->second;
}

const std::string& Vocabulary::word_of(int64_t id) const {
  if (id < 0 || id >= size()) {
    throw InvalidArgument("id = " + std::to_string(id) + " is outside the allowed range [0, " +
                          std::to_string(size() - 1) + "]");
  }
  return words_[static_cast<std::size_t>(id)];
}

int64_t Vocabulary::count_of(int64_t id) const {
  word_of(id);
  return counts_[static_cast<std::size_t>(id)];
}

EncodedCaption Vocabulary::encode(const std::string& text, int64_t max_tokens) const {
  if (max_tokens < 2 || max_tokens > kMaxTokensLimit) {
    throw InvalidArgument("max_tokens = " + std::to_string(max_tokens) +
                          " is outside the allowed range [2, " + std::to_string(kMaxTokensLimit) +
                          "] ([CLS] and at least one word)");
  }
  auto words = tokenize_caption(text);
  EncodedCaption out;
  out.n_words = static_cast<int64_t>(words.size());
  const int64_t n_kept = std::min<int64_t>(out.n_words, max_tokens - 1);
  out.n_truncated = out.n_words - n_kept;
  out.ids.reserve(static_cast<std::size_t>(n_kept + 1));
  out.ids.push_back(kClsId);
  for (int64_t i = 0; i < n_kept; ++i) {
    int64_t id = id_of(words[static_cast<std::size_t>(i)]);
    if (id == kUnkId) ++out.n_unknown;
    out.ids.push_back(id);
  }
  return out;
}

std::string Vocabulary::to_json() const {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["special_tokens"] = special_tokens();
  j["words"] = std::vector<std::string>(words_.begin() + kNumSpecialTokens, words_.end());
  j["counts"] = std::vector<int64_t>(counts_.begin() + kNumSpecialTokens, counts_.end());
  return j.dump(1);
}

Vocabulary Vocabulary::from_json(const std::string& text, const std::string& source_name) {
  auto fail = [&](const std::string& what) -> FormatError {
    return FormatError(source_name + ": not a text vocabulary: " + what);
  };
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number too large
    throw fail(std::string("invalid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw fail("the top level must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& key = it.key();
    if (key != "format" && key != "version" && key != "special_tokens" && key != "words" &&
        key != "counts") {
      throw fail("unknown field '" + key + "'");
    }
  }
  if (!j.contains("format") || !j["format"].is_string() || j["format"] != kFormat) {
    throw fail(std::string("field format must be \"") + kFormat + "\"");
  }
  if (!j.contains("version") || !j["version"].is_number_integer()) {
    throw fail("field version must be an integer");
  }
  if (j["version"].get<int64_t>() != kVersion) {
    throw fail("version " + std::to_string(j["version"].get<int64_t>()) +
               " is not supported (this build reads version " + std::to_string(kVersion) + ")");
  }
  if (!j.contains("special_tokens") || j["special_tokens"] != Json(special_tokens())) {
    throw fail("field special_tokens must be [\"[PAD]\", \"[UNK]\", \"[CLS]\"]");
  }
  if (!j.contains("words") || !j["words"].is_array()) throw fail("field words must be an array");
  if (!j.contains("counts") || !j["counts"].is_array()) {
    throw fail("field counts must be an array");
  }
  const Json& words = j["words"];
  const Json& counts = j["counts"];
  if (words.size() != counts.size()) {
    throw fail("words has " + std::to_string(words.size()) + " entries but counts has " +
               std::to_string(counts.size()));
  }
  Vocabulary vocabulary;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string where = "words[" + std::to_string(i) + "]";
    if (!words[i].is_string()) throw fail(where + " must be a string");
    auto word = words[i].get<std::string>();
    if (!is_valid_utf8(word)) throw fail(where + " is not valid UTF-8");
    auto split = split_words(word);
    if (split.size() != 1 || split[0] != word) {
      throw fail(where + " = \"" + word + "\" is not one lower-case word of the tokenizer");
    }
    if (vocabulary.index_.count(word)) throw fail(where + " = \"" + word + "\" is repeated");
    if (!counts[i].is_number_integer() || counts[i].get<int64_t>() < 0) {
      throw fail("counts[" + std::to_string(i) + "] must be a non-negative integer");
    }
    vocabulary.add(word, counts[i].get<int64_t>());
  }
  return vocabulary;
}

void Vocabulary::save(const std::string& path) const {
  write_file_atomic(path, to_json());
}

Vocabulary Vocabulary::load(const std::string& path) {
  return from_json(read_file(path, file_limits::vocabulary), path);
}

bool operator==(const Vocabulary& a, const Vocabulary& b) {
  if (a.size() != b.size()) return false;
  for (int64_t id = 0; id < a.size(); ++id) {
    if (a.word_of(id) != b.word_of(id) || a.count_of(id) != b.count_of(id)) return false;
  }
  return true;
}

}  // namespace hitmm
