#include "hitmm/sample/edit_roles.h"

#include <cctype>
#include <utility>
#include <vector>

namespace hitmm {

namespace {

// The text's words, lowercased, split at anything that is not a letter or a digit.
std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words(1);
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      words.back() += static_cast<char>(std::tolower(c));
    } else if (!words.back().empty()) {
      words.emplace_back();
    }
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

// 0 / 1 for words naming a person's place ("first", "1", "one" after "person"), else -1.
int ordinal(const std::string& word, const std::string& before) {
  if (word == "first") return 0;
  if (word == "second") return 1;
  if (before == "person" && (word == "1" || word == "one")) return 0;
  if (before == "person" && (word == "2" || word == "two")) return 1;
  return -1;
}

// The subject (0, 1 or -1) and the index of its word. The subject comes before the first
// verb-like word; in the captions' forms it is one of the first three words ("the first person
// ...", "person 2 ...", "first, the second person ...").
std::pair<int, size_t> subject_of(const std::vector<std::string>& words) {
  for (size_t i = 0; i < words.size() && i < 3; ++i) {
    const int who = ordinal(words[i], i ? words[i - 1] : "");
    if (who >= 0) return {who, i};
  }
  return {-1, 0};
}

}  // namespace

int text_subject(const std::string& text) { return subject_of(words_of(text)).first; }

int text_actor(const std::string& text) {
  const auto words = words_of(text);
  const auto [subject, at] = subject_of(words);
  if (subject < 0) return -1;
  // The other person named within four words after "by", "from", "of", "as" or "where" is the
  // one who acts: "the second person is pushed by the first", "... blocks a punch from the first",
  // "... is hoisted by the hand of the first", "... glances where the first indicates".
  static const char* const markers[] = {"by", "from", "of", "as", "where"};
  for (size_t i = at + 1; i < words.size(); ++i) {
    if (ordinal(words[i], words[i - 1]) != 1 - subject) continue;
    for (size_t k = i >= 4 ? i - 4 : 0; k < i; ++k) {
      for (const char* m : markers) {
        if (words[k] == m) return 1 - subject;
      }
    }
  }
  return subject;
}

EditRoles edit_roles(const std::string& text) {
  EditRoles roles;
  roles.swap = text_actor(text) == 1;
  roles.text = roles.swap ? swap_person_words(text) : text;
  return roles;
}

std::string swap_person_words(const std::string& text) {
  std::string out;
  std::string word, previous;
  auto flush = [&] {
    if (word.empty()) return;
    std::string lower;
    for (char ch : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const int who = ordinal(lower, previous);
    std::string replaced = word;
    if (who >= 0) {
      static const char* const names[2][3] = {{"first", "1", "one"}, {"second", "2", "two"}};
      const int form = lower == "first" || lower == "second" ? 0 : (std::isdigit(static_cast<unsigned char>(lower[0])) ? 1 : 2);
      replaced = names[1 - who][form];
      if (std::isupper(static_cast<unsigned char>(word[0]))) replaced[0] = static_cast<char>(std::toupper(replaced[0]));
    }
    out += replaced;
    previous = lower;
    word.clear();
  };
  for (char ch : text) {
    if (std::isalnum(static_cast<unsigned char>(ch))) {
      word += ch;
    } else {
      flush();
      out += ch;
    }
  }
  flush();
  return out;
}

}  // namespace hitmm
