#include "hitmm/text/wordnet.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <string_view>
#include <utility>

#include "hitmm/core/errors.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"

namespace hitmm {

namespace {

constexpr std::array<const char*, n_parts_of_speech> kFileNames = {"verb", "noun", "adj", "adv"};
constexpr std::array<char, n_parts_of_speech> kPosLetters = {'v', 'n', 'a', 'r'};

// Morphy's detachment rules: (suffix, ending, inflection) per part of speech.
struct SuffixRule {
  std::string_view suffix;
  std::string_view ending;
  std::string_view inflection;
};
const std::vector<SuffixRule>& suffix_rules(PartOfSpeech pos) {
  static const std::array<std::vector<SuffixRule>, n_parts_of_speech> rules = {{
      {{"s", "", "s"}, {"ies", "y", "s"}, {"es", "e", "s"}, {"es", "", "s"},
       {"ed", "e", "ed"}, {"ed", "", "ed"}, {"ing", "e", "ing"}, {"ing", "", "ing"}},
      {{"s", "", "s"}, {"ses", "s", "s"}, {"xes", "x", "s"}, {"zes", "z", "s"},
       {"ches", "ch", "s"}, {"shes", "sh", "s"}, {"men", "man", "s"}, {"ies", "y", "s"}},
      {{"er", "", "er"}, {"est", "", "est"}, {"er", "e", "er"}, {"est", "e", "est"}},
      {},
  }};
  return rules[static_cast<std::size_t>(pos)];
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

// The inflection of an irregular form (an *.exc entry), from its ending and part of speech.
std::string irregular_inflection(const std::string& form, PartOfSpeech pos) {
  if (pos == PartOfSpeech::verb) {
    if (ends_with(form, "ing")) return "ing";
    return ends_with(form, "s") ? "s" : "ed";
  }
  if (pos == PartOfSpeech::noun) return "s";
  if (pos == PartOfSpeech::adjective) return ends_with(form, "est") ? "est" : "er";
  return "";
}

// Space-separated fields of one line (up to '\n' or the end).
std::vector<std::string_view> fields_of(std::string_view bytes, std::size_t start) {
  std::vector<std::string_view> out;
  std::size_t end = bytes.find('\n', start);
  if (end == std::string_view::npos) end = bytes.size();
  std::size_t i = start;
  while (i < end) {
    while (i < end && bytes[i] == ' ') ++i;
    std::size_t j = i;
    while (j < end && bytes[j] != ' ') ++j;
    if (j > i) out.push_back(bytes.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_number(std::string_view text, int base, uint64_t& out) {
  if (text.empty() || text.size() > 12) return false;
  uint64_t value = 0;
  for (char c : text) {
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (base == 16 && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (base == 16 && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (digit < 0 || digit >= base) return false;
    value = value * static_cast<uint64_t>(base) + static_cast<uint64_t>(digit);
  }
  out = value;
  return true;
}

std::string line_of(std::string_view bytes, std::size_t start) {
  std::size_t end = bytes.find('\n', start);
  return std::string(bytes.substr(start, std::min<std::size_t>(end - start, 80)));
}

// The definition of a synset line's gloss ("... | side by side; \"anchored close aboard\""): the
// text after " | " up to the first ';', trimmed; "" when the line has no gloss.
std::string definition_of(std::string_view bytes, std::size_t start) {
  std::size_t end = bytes.find('\n', start);
  if (end == std::string_view::npos) end = bytes.size();
  const std::string_view line = bytes.substr(start, end - start);
  const std::size_t bar = line.find(" | ");
  if (bar == std::string_view::npos) return "";
  std::string_view gloss = line.substr(bar + 3);
  gloss = gloss.substr(0, gloss.find(';'));
  while (!gloss.empty() && gloss.back() == ' ') gloss.remove_suffix(1);
  while (!gloss.empty() && gloss.front() == ' ') gloss.remove_prefix(1);
  return std::string(gloss);
}

bool is_licence_line(std::string_view bytes, std::size_t start) {
  return bytes.size() >= start + 2 && bytes[start] == ' ' && bytes[start + 1] == ' ';
}

// Checks an index file (entry lines sorted, each "lemma pos ..."); the entry lines' offsets.
std::vector<uint32_t> check_index(const std::string& path, const std::string& bytes, char letter) {
  std::vector<uint32_t> lines;
  std::string_view previous;
  std::size_t start = 0;
  int64_t line_number = 0;
  while (start < bytes.size()) {
    ++line_number;
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    if (!is_licence_line(bytes, start)) {
      const std::string_view line(bytes.data() + start, end - start);
      const std::size_t space = line.find(' ');
      if (space == 0 || space == std::string_view::npos || space + 2 > line.size() ||
          line[space + 1] != letter || (space + 2 < line.size() && line[space + 2] != ' ')) {
        throw FormatError(path + ": line " + std::to_string(line_number) + " (\"" + line_of(bytes, start) +
                          "\") is not a WordNet index entry \"lemma " + letter + " ...\"");
      }
      const std::string_view lemma = line.substr(0, space);
      if (!lines.empty() && !(previous < lemma)) {
        throw FormatError(path + ": line " + std::to_string(line_number) + " (\"" + std::string(lemma) +
                          "\") is out of order; a WordNet index is sorted by lemma");
      }
      previous = lemma;
      lines.push_back(static_cast<uint32_t>(start));
    }
    start = end + 1;
  }
  if (lines.empty()) throw FormatError(path + ": holds no index entry; not a WordNet index file");
  return lines;
}

// Checks a data file: each synset line starts with its own byte offset (8 digits).
void check_data(const std::string& path, const std::string& bytes) {
  std::size_t start = 0;
  int64_t n_synsets = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    if (!is_licence_line(bytes, start)) {
      uint64_t offset = 0;
      if (end - start < 9 || bytes[start + 8] != ' ' ||
          !parse_number(std::string_view(bytes.data() + start, 8), 10, offset) || offset != start) {
        throw FormatError(path + ": byte " + std::to_string(start) + ": expected the synset line of offset " +
                          std::to_string(start) + ", found \"" + line_of(bytes, start) +
                          "\"; not a WordNet data file (or a truncated or edited one)");
      }
      ++n_synsets;
    }
    start = end + 1;
  }
  if (n_synsets == 0) throw FormatError(path + ": holds no synset; not a WordNet data file");
}

std::unordered_map<std::string, std::vector<std::string>> parse_exceptions(const std::string& path,
                                                                           const std::string& bytes) {
  std::unordered_map<std::string, std::vector<std::string>> out;
  std::size_t start = 0;
  int64_t line_number = 0;
  while (start < bytes.size()) {
    ++line_number;
    auto fields = fields_of(bytes, start);
    std::size_t end = bytes.find('\n', start);
    start = end == std::string::npos ? bytes.size() : end + 1;
    if (fields.empty()) continue;
    if (fields.size() < 2) {
      throw FormatError(path + ": line " + std::to_string(line_number) +
                        " must be \"form lemma [lemma ...]\"; not a WordNet exception list");
    }
    auto& lemmas = out[std::string(fields[0])];
    for (std::size_t k = 1; k < fields.size(); ++k) lemmas.emplace_back(fields[k]);
  }
  return out;
}

PartOfSpeech pos_of_letter(char letter, bool& ok) {
  ok = true;
  switch (letter) {
    case 'v': return PartOfSpeech::verb;
    case 'n': return PartOfSpeech::noun;
    case 'a':
    case 's': return PartOfSpeech::adjective;
    case 'r': return PartOfSpeech::adverb;
    default: ok = false; return PartOfSpeech::noun;
  }
}

}  // namespace

const char* part_of_speech_name(PartOfSpeech pos) { return kFileNames[static_cast<std::size_t>(pos)]; }

WordNet WordNet::load(const std::string& dir) {
  WordNet wn;
  wn.dir_ = dir;
  const std::string prefix = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  for (int p = 0; p < n_parts_of_speech; ++p) {
    const std::string name = kFileNames[static_cast<std::size_t>(p)];
    Index& index = wn.index_[static_cast<std::size_t>(p)];
    index.path = prefix + "index." + name;
    index.bytes = read_file(index.path, file_limits::text_list);
    index.lines = check_index(index.path, index.bytes, kPosLetters[static_cast<std::size_t>(p)]);
    Data& data = wn.data_[static_cast<std::size_t>(p)];
    data.path = prefix + "data." + name;
    data.bytes = read_file(data.path, file_limits::text_list);
    check_data(data.path, data.bytes);
    const std::string exc = prefix + name + ".exc";
    wn.exceptions_[static_cast<std::size_t>(p)] = parse_exceptions(exc, read_file(exc, file_limits::text_list));
  }
  return wn;
}

int64_t WordNet::find_line(const Index& index, const std::string& lemma) const {
  auto key_of = [&](uint32_t start) {
    const std::string_view rest(index.bytes.data() + start, index.bytes.size() - start);
    return rest.substr(0, rest.find(' '));
  };
  auto it = std::lower_bound(index.lines.begin(), index.lines.end(), lemma,
                             [&](uint32_t start, const std::string& key) { return key_of(start) < key; });
  if (it == index.lines.end() || key_of(*it) != lemma) return -1;
  return static_cast<int64_t>(*it);
}

bool WordNet::in_index(const std::string& lemma, PartOfSpeech pos) const {
  return find_line(index_[static_cast<std::size_t>(pos)], lemma) >= 0;
}

std::vector<Lemma> WordNet::morphy(const std::string& word) const {
  std::vector<Lemma> out;
  auto add = [&](const std::string& lemma, PartOfSpeech pos, const std::string& inflection) {
    for (const auto& l : out) {
      if (l.lemma == lemma && l.pos == pos) return;
    }
    if (in_index(lemma, pos)) out.push_back({lemma, pos, inflection});
  };
  if (word.empty()) return out;
  for (int p = 0; p < n_parts_of_speech; ++p) {
    const auto pos = static_cast<PartOfSpeech>(p);
    add(word, pos, "");
    const auto& exceptions = exceptions_[static_cast<std::size_t>(p)];
    auto it = exceptions.find(word);
    if (it != exceptions.end()) {
      for (const auto& lemma : it->second) add(lemma, pos, irregular_inflection(word, pos));
    }
    // Like WordNet's morphy, nouns in "ss" and words of two letters are not detached.
    if (pos == PartOfSpeech::noun && (ends_with(word, "ss") || word.size() <= 2)) continue;
    for (const auto& rule : suffix_rules(pos)) {
      if (word.size() <= rule.suffix.size() || !ends_with(word, rule.suffix)) continue;
      const std::string base = word.substr(0, word.size() - rule.suffix.size()) + std::string(rule.ending);
      add(base, pos, std::string(rule.inflection));
    }
  }
  return out;
}

LemmaSenses WordNet::senses(const std::string& lemma, PartOfSpeech pos) const {
  const Index& index = index_[static_cast<std::size_t>(pos)];
  const int64_t start = find_line(index, lemma);
  LemmaSenses out;
  if (start < 0) return out;
  auto fail = [&]() -> FormatError {
    return FormatError(index.path + ": the entry of '" + lemma + "' (\"" + line_of(index.bytes, start) +
                       "\") is not \"lemma pos n_synsets n_pointers [pointers] n_senses n_tagged offsets\"");
  };
  auto f = fields_of(index.bytes, static_cast<std::size_t>(start));
  uint64_t n_synsets = 0, n_pointers = 0, n_tagged = 0;
  if (f.size() < 4 || !parse_number(f[2], 10, n_synsets) || !parse_number(f[3], 10, n_pointers)) throw fail();
  const std::size_t first = 4 + n_pointers + 2;
  if (f.size() != first + n_synsets || !parse_number(f[first - 1], 10, n_tagged)) throw fail();
  out.n_tagged = static_cast<int64_t>(n_tagged);
  for (std::size_t k = first; k < f.size(); ++k) {
    uint64_t offset = 0;
    if (!parse_number(f[k], 10, offset) || offset >= data_[static_cast<std::size_t>(pos)].bytes.size()) throw fail();
    out.synsets.push_back({pos, static_cast<uint32_t>(offset)});
  }
  return out;
}

Synset WordNet::synset(SynsetId id) const {
  const Data& data = data_[static_cast<std::size_t>(id.pos)];
  auto fail = [&](const std::string& what) -> FormatError {
    return FormatError(data.path + ": byte " + std::to_string(id.offset) + ": " + what);
  };
  if (id.offset >= data.bytes.size() || (id.offset > 0 && data.bytes[id.offset - 1] != '\n')) {
    throw fail("no synset line starts there");
  }
  auto f = fields_of(data.bytes, id.offset);
  uint64_t offset = 0, lexicographer_file = 0, n_words = 0, n_pointers = 0;
  if (f.size() < 4 || !parse_number(f[0], 10, offset) || offset != id.offset ||
      !parse_number(f[1], 10, lexicographer_file) || !parse_number(f[3], 16, n_words)) {
    throw fail("not a synset line (\"" + line_of(data.bytes, id.offset) + "\")");
  }
  const std::size_t pointer_count = 4 + 2 * n_words;
  if (f.size() <= pointer_count || !parse_number(f[pointer_count], 10, n_pointers) ||
      f.size() < pointer_count + 1 + 4 * n_pointers) {
    throw fail("a synset line with too few fields (\"" + line_of(data.bytes, id.offset) + "\")");
  }
  Synset out;
  out.id = id;
  out.lexicographer_file = static_cast<int64_t>(lexicographer_file);
  for (std::size_t w = 0; w < n_words; ++w) {
    std::string_view word = f[4 + 2 * w];
    word = word.substr(0, word.find('('));  // adjective markers: "galore(ip)"
    out.words.emplace_back(word);
  }
  for (std::size_t k = 0; k < n_pointers; ++k) {
    const std::size_t at = pointer_count + 1 + 4 * k;
    uint64_t target = 0;
    bool ok = f[at + 2].size() == 1;
    const PartOfSpeech pos = pos_of_letter(ok ? f[at + 2][0] : '?', ok);
    if (!ok || !parse_number(f[at + 1], 10, target)) {
      throw fail("pointer " + std::to_string(k) + " is not \"symbol offset pos source/target\"");
    }
    out.pointers.push_back({std::string(f[at]), {pos, static_cast<uint32_t>(target)}});
  }
  return out;
}

std::string WordNet::definition(SynsetId id) const {
  synset(id);  // the line checked as the synset's
  return definition_of(data_[static_cast<std::size_t>(id.pos)].bytes, id.offset);
}

std::string default_wordnet_dir() {
  const char* dir = std::getenv("HITMM_WORDNET_DIR");
  return dir && *dir ? std::string(dir) : std::string("/usr/share/wordnet");
}

std::shared_ptr<const WordNet> shared_wordnet(const std::string& dir) {
  static std::mutex mutex;
  static std::unordered_map<std::string, std::shared_ptr<const WordNet>> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(dir);
  if (it != loaded.end()) return it->second;
  auto wn = std::make_shared<const WordNet>(WordNet::load(dir));
  loaded.emplace(dir, wn);
  return wn;
}

}  // namespace hitmm
