#include "hitmm/text/lexical_front_end.h"

#include <algorithm>
#include <iterator>
#include <tuple>
#include <unordered_set>
#include <utility>

#include "hitmm/core/errors.h"
#include "hitmm/text/caption_tokenizer.h"
#include "stop_words.h"

namespace hitmm {

namespace {

// A synset reached by the search: the edges' cost so far, hypernyms walked, where it started.
struct Visit {
  SynsetId id;
  int64_t n_up = 0;
  int64_t start_rank = 0;  // order of the start sense: verbs' senses first, then nouns', ...
};

// A vocabulary word the search met; compared by the tie rules of the header.
struct Candidate {
  int64_t cost = 0;
  int64_t start_rank = 0;
  int64_t inflection_change = 0;  // 0 the same, 1 a noun's number only, 2 another
  int64_t count = 0;
  std::string word;

  bool operator<(const Candidate& o) const {
    return std::make_tuple(cost, start_rank, inflection_change, -count, word) <
           std::make_tuple(o.cost, o.start_rank, o.inflection_change, -o.count, o.word);
  }
};

// Edge costs by pointer symbol; 0 for pointers the search does not follow.
int64_t edge_cost(const std::string& symbol) {
  if (symbol == "@" || symbol == "@i") return 1;  // hypernym (instance)
  if (symbol == "+" || symbol == "$" || symbol == "&") return 1;
  if (symbol == "~" || symbol == "~i") return 3;  // hyponym: a narrower word is another kind
  return 0;
}
bool is_hypernym(const std::string& symbol) { return symbol == "@" || symbol == "@i"; }
bool is_hyponym(const std::string& symbol) { return symbol == "~" || symbol == "~i"; }

bool is_number(const std::string& inflection) { return inflection.empty() || inflection == "s"; }

// Whether a verb sense is of what bodies do: its lexicographer file is body (29), communication
// (32: wave, salute, talk), competition (33), contact (35), motion (38), possession (40: give,
// take) or social (41: greet, meet). The other verb files (change, cognition, consumption,
// creation, emotion, perception, stative, weather) are a motion prompt's rarer reading: "strikes"
// as "affects" (emotion), "inclines" as "tends" (stative); starting from them costs one step more.
bool is_bodily_verb_sense(const Synset& sense) {
  static const std::unordered_set<int64_t> files{29, 32, 33, 35, 38, 40, 41};
  return sense.id.pos != PartOfSpeech::verb || files.count(sense.lexicographer_file) > 0;
}

// How many hypernyms up a kind of person may lie below "person" ("stranger": intruder, unwelcome
// person, person).
constexpr int64_t kPersonDepth = 6;

// Words after which a noun is meant: articles, demonstratives, quantifiers, numbers, possessives.
bool is_determiner(const std::string& word) {
  static const std::unordered_set<std::string> words{
      "a", "an", "the", "this", "that", "these", "those", "one", "another", "other", "each",
      "every", "both", "either", "neither", "some", "any", "two", "three", "several", "my",
      "your", "his", "her", "its", "our", "their", "whose"};
  return words.count(word) > 0;
}

// Articles and possessives, which a verb does not follow ("one", "other" and "both" may precede
// one: "the other waves"; "her" is left out, an object too: "helps her stand").
bool is_article(const std::string& word) {
  static const std::unordered_set<std::string> words{"a", "an", "the", "my", "your", "his", "its", "our", "their"};
  return words.count(word) > 0;
}

// The adjectives an adverb lemma is derived from: the pertainyms of its tagged senses, or of its
// first (most frequent) sense only.
std::vector<SynsetId> derived_adjectives(const WordNet& wordnet, const std::string& adverb, bool first_only) {
  std::vector<SynsetId> out;
  const auto senses = wordnet.senses(adverb, PartOfSpeech::adverb);
  const std::size_t n_start =
      first_only ? 1 : std::max<std::size_t>(1, static_cast<std::size_t>(senses.n_tagged));
  for (std::size_t k = 0; k < senses.synsets.size() && k < n_start; ++k) {
    for (const auto& pointer : wordnet.synset(senses.synsets[k]).pointers) {
      if (pointer.symbol == "\\" && pointer.target.pos == PartOfSpeech::adjective) out.push_back(pointer.target);
    }
  }
  return out;
}

// An adjective, the synsets of its cluster ("similar to", 1 step) and those it or they "also see"
// (2 steps), each with its fewest steps.
std::vector<std::pair<SynsetId, int64_t>> adjective_cluster(const WordNet& wordnet, SynsetId adjective) {
  std::vector<std::pair<SynsetId, int64_t>> out{{adjective, 0}};
  auto add = [&](SynsetId id, int64_t steps) {
    for (const auto& [seen, s] : out) {
      if (seen == id) return;
    }
    out.push_back({id, steps});
  };
  const Synset head = wordnet.synset(adjective);
  for (const auto& p : head.pointers) {
    if (p.symbol == "&") add(p.target, 1);
  }
  const std::size_t n_cluster = out.size();
  for (std::size_t i = 0; i < n_cluster; ++i) {
    for (const auto& p : wordnet.synset(out[i].first).pointers) {
      if (p.symbol == "^" && p.target.pos == PartOfSpeech::adjective) add(p.target, 2);
    }
  }
  return out;
}

bool has_capital(const std::string& word) {
  return std::any_of(word.begin(), word.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
}

}  // namespace

std::string PromptReading::describe() const {
  std::string out = "\"" + text + "\"";
  if (!changed()) return out;
  std::string notes;
  for (const auto& m : mappings) notes += (notes.empty() ? "" : ", ") + m.word + " -> " + m.as;
  if (!unknown.empty()) {
    if (!notes.empty()) notes += "; ";
    notes += "unknown: ";
    for (std::size_t i = 0; i < unknown.size(); ++i) notes += (i ? ", " : "") + unknown[i];
  }
  return out + " (" + notes + ")";
}

PromptReading read_verbatim(const Vocabulary& vocabulary, const std::string& text) {
  PromptReading out;
  for (const auto& word : tokenize_caption(text)) {
    out.text += (out.text.empty() ? "" : " ") + word;
    if (vocabulary.id_of(word) == kUnkId &&
        std::find(out.unknown.begin(), out.unknown.end(), word) == out.unknown.end()) {
      out.unknown.push_back(word);
    }
  }
  return out;
}

void LexicalOptions::validate() const {
  if (max_cost < 0 || max_cost > 4) {
    throw InvalidArgument("lexical options: max_cost = " + std::to_string(max_cost) +
                          " is outside the allowed range [0, 4]");
  }
}

LexicalFrontEnd::LexicalFrontEnd(const Vocabulary& vocabulary, std::shared_ptr<const WordNet> wordnet,
                                 const LexicalOptions& options)
    : wordnet_(std::move(wordnet)), options_(options) {
  options_.validate();
  if (!wordnet_) throw InvalidArgument("LexicalFrontEnd: no WordNet");
  for (int64_t id = kNumSpecialTokens; id < vocabulary.size(); ++id) {
    const std::string& word = vocabulary.word_of(id);
    known_.insert(word);
    if (text_detail::is_stop_word(word)) continue;
    const auto readings = wordnet_->morphy(word);
    for (const auto& lemma : readings) {
      auto& forms = forms_[lemma.lemma];
      const bool filed = std::any_of(forms.begin(), forms.end(), [&](const Form& f) { return f.word == word; });
      if (!filed) forms.push_back({word, lemma.inflection, vocabulary.count_of(id)});
    }
    // An adverb ("slowly", not a word that is an adjective too: "big" also means "boastfully") under
    // the adjectives it is derived from, their clusters, their "also see".
    const bool adverb_only = !readings.empty() && std::all_of(readings.begin(), readings.end(), [](const Lemma& l) {
      return l.pos == PartOfSpeech::adverb;
    });
    if (!adverb_only) continue;
    for (const SynsetId adjective : derived_adjectives(*wordnet_, word, false)) {
      for (const auto& [key, steps] : adjective_cluster(*wordnet_, adjective)) {
        adverbs_[key].push_back({word, steps, vocabulary.count_of(id)});
      }
    }
  }
  const auto person = wordnet_->senses("person", PartOfSpeech::noun).synsets;
  if (!person.empty()) person_ = person.front();
  if (known_.count("person")) person_singular_ = "person";
  for (const char* plural : {"people", "persons"}) {
    if (person_plural_.empty() && known_.count(plural)) person_plural_ = plural;
  }
}

std::string LexicalFrontEnd::person_word(const std::string& word) const {
  if (!person_) return "";
  for (const auto& l : wordnet_->morphy(word)) {
    if (l.pos != PartOfSpeech::noun || !is_number(l.inflection)) continue;
    const std::string& as = l.inflection.empty() ? person_singular_ : person_plural_;
    if (as.empty()) continue;
    const auto senses = wordnet_->senses(l.lemma, PartOfSpeech::noun);
    const std::size_t n_start = std::max<std::size_t>(1, static_cast<std::size_t>(senses.n_tagged));
    // Breadth first up the hypernyms of the tagged senses, at most kPersonDepth levels.
    std::vector<SynsetId> level(senses.synsets.begin(),
                                senses.synsets.begin() + static_cast<std::ptrdiff_t>(std::min(n_start, senses.synsets.size())));
    std::unordered_set<SynsetId, SynsetIdHash> seen(level.begin(), level.end());
    for (int64_t depth = 0; depth <= kPersonDepth && !level.empty(); ++depth) {
      std::vector<SynsetId> next;
      for (const SynsetId id : level) {
        if (id == *person_) return as;
        for (const auto& pointer : wordnet_->synset(id).pointers) {
          if (is_hypernym(pointer.symbol) && seen.insert(pointer.target).second) next.push_back(pointer.target);
        }
      }
      level = std::move(next);
    }
  }
  return "";
}

std::string LexicalFrontEnd::map_word(const std::string& word, bool after_determiner, bool after_article) const {
  if (known_.count(word) || text_detail::is_stop_word(word)) return word;
  const auto lemmas = wordnet_->morphy(word);  // verbs first
  for (const auto& l : lemmas) {
    if (known_.count(l.lemma) && !text_detail::is_stop_word(l.lemma)) return l.lemma;
  }
  if (lemmas.empty()) return "";
  if (after_determiner) {
    // A noun is meant: a kind of person reads as the nearest noun for one ("the boy" -> man), else
    // as the word for a person ("two dancers" -> people, not the dancing they do).
    const std::string person = person_word(word);
    if (!person.empty()) {
      std::vector<Lemma> nouns;
      std::copy_if(lemmas.begin(), lemmas.end(), std::back_inserter(nouns),
                   [](const Lemma& l) { return l.pos == PartOfSpeech::noun; });
      const std::string nearest = search(nouns);
      return !nearest.empty() && !person_word(nearest).empty() ? nearest : person;
    }
  }
  // After an article a verb is not meant ("a single high five", "a couple of steps"): its other
  // readings, when it has any, are searched alone.
  std::vector<Lemma> readings = lemmas;
  if (after_article && std::any_of(lemmas.begin(), lemmas.end(), [](const Lemma& l) { return l.pos != PartOfSpeech::verb; })) {
    readings.erase(std::remove_if(readings.begin(), readings.end(), [](const Lemma& l) { return l.pos == PartOfSpeech::verb; }),
                   readings.end());
  }
  const std::string nearest = search(readings);
  if (!nearest.empty()) return nearest;
  const std::string adverb = adverb_word(readings);
  return adverb.empty() ? definition_phrase(readings) : adverb;
}

std::string LexicalFrontEnd::definition_phrase(const std::vector<Lemma>& lemmas) const {
  constexpr std::size_t kMaxWords = 3;
  for (const auto& l : lemmas) {
    if (l.pos != PartOfSpeech::adverb || !l.inflection.empty()) continue;
    const auto senses = wordnet_->senses(l.lemma, PartOfSpeech::adverb);
    if (senses.synsets.empty()) continue;
    std::vector<std::string> words;
    try {
      words = tokenize_caption(wordnet_->definition(senses.synsets.front()));
    } catch (const InvalidArgument&) {
      continue;  // an empty or unreadable definition
    }
    if (words.empty() || words.size() > kMaxWords) continue;
    const bool all_known = std::all_of(words.begin(), words.end(), [&](const std::string& w) { return known_.count(w) > 0; });
    const bool says_something =
        std::any_of(words.begin(), words.end(), [](const std::string& w) { return !text_detail::is_stop_word(w); });
    if (!all_known || !says_something) continue;
    std::string phrase;
    for (const auto& w : words) phrase += (phrase.empty() ? "" : " ") + w;
    return phrase;
  }
  return "";
}

std::string LexicalFrontEnd::adverb_word(const std::vector<Lemma>& lemmas) const {
  constexpr int64_t kMaxSteps = 3;
  std::tuple<int64_t, int64_t, std::string> best{kMaxSteps + 1, 0, ""};  // steps, -count, word
  for (const auto& l : lemmas) {
    if (l.pos != PartOfSpeech::adverb || !l.inflection.empty()) continue;
    // Its first sense only: a rarer one strays ("loudly" as "obstreperously" reached "reluctantly").
    for (const SynsetId adjective : derived_adjectives(*wordnet_, l.lemma, true)) {
      for (const auto& [key, steps] : adjective_cluster(*wordnet_, adjective)) {
        auto it = adverbs_.find(key);
        if (it == adverbs_.end()) continue;
        for (const AdverbKey& a : it->second) {
          best = std::min(best, std::make_tuple(steps + a.steps, -a.count, a.word));
        }
      }
    }
  }
  return std::get<0>(best) <= kMaxSteps ? std::get<2>(best) : "";
}

std::string LexicalFrontEnd::search(const std::vector<Lemma>& lemmas) const {
  if (lemmas.empty()) return "";
  const std::string& inflection = lemmas.front().inflection;
  const bool has_verb = lemmas.front().pos == PartOfSpeech::verb;

  // levels[c]: the synsets first reached at cost c, in the order they were reached.
  std::vector<std::vector<Visit>> levels(static_cast<std::size_t>(options_.max_cost + 1));
  int64_t rank = 0;
  for (const auto& l : lemmas) {
    const auto senses = wordnet_->senses(l.lemma, l.pos);
    const std::size_t n_start = std::max<std::size_t>(1, static_cast<std::size_t>(senses.n_tagged));
    const int64_t pos_cost = has_verb && l.pos != PartOfSpeech::verb ? 1 : 0;
    for (std::size_t k = 0; k < senses.synsets.size() && k < n_start; ++k, ++rank) {
      const int64_t cost = pos_cost + (is_bodily_verb_sense(wordnet_->synset(senses.synsets[k])) ? 0 : 1);
      if (cost <= options_.max_cost) levels[static_cast<std::size_t>(cost)].push_back({senses.synsets[k], 0, rank});
    }
  }

  std::unordered_set<SynsetId, SynsetIdHash> seen;
  Candidate best;
  bool found = false;
  for (int64_t c = 0; c <= options_.max_cost; ++c) {
    if (found && best.cost < c) break;  // nothing reached from here on can be cheaper or tie
    for (std::size_t i = 0; i < levels[static_cast<std::size_t>(c)].size(); ++i) {
      const Visit visit = levels[static_cast<std::size_t>(c)][i];
      if (!seen.insert(visit.id).second) continue;
      const Synset synset = wordnet_->synset(visit.id);
      for (const auto& lemma : synset.words) {
        if (has_capital(lemma)) continue;
        auto it = forms_.find(lemma);
        if (it == forms_.end()) continue;
        for (const auto& form : it->second) {
          // A noun's number rarely changes the motion meant: "buddy" -> "friends" is no change.
          const bool number_only = synset.id.pos == PartOfSpeech::noun && is_number(form.inflection) &&
                                   is_number(inflection);
          const int64_t change = form.inflection == inflection ? 0 : number_only ? 1 : 2;
          Candidate candidate{c + (change == 2 ? 1 : 0), visit.start_rank, change, form.count, form.word};
          if (candidate.cost > options_.max_cost) continue;
          if (!found || candidate < best) best = candidate;
          found = true;
        }
      }
      for (const auto& pointer : synset.pointers) {
        const int64_t step = edge_cost(pointer.symbol);
        if (step == 0 || c + step > options_.max_cost || seen.count(pointer.target)) continue;
        if (visit.n_up > 0 && (is_hypernym(pointer.symbol) || is_hyponym(pointer.symbol))) continue;
        levels[static_cast<std::size_t>(c + step)].push_back(
            {pointer.target, visit.n_up + (is_hypernym(pointer.symbol) ? 1 : 0), visit.start_rank});
      }
    }
  }
  return found ? best.word : "";
}

PromptReading LexicalFrontEnd::read(const std::string& text) const {
  const auto words = tokenize_caption(text);
  std::size_t n_bytes = words.size() - 1;  // the spaces
  for (const auto& w : words) n_bytes += w.size();
  PromptReading out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    std::string as = map_word(word, i > 0 && is_determiner(words[i - 1]), i > 0 && is_article(words[i - 1]));
    if (!as.empty() && as != word) {
      if (n_bytes - word.size() + as.size() > kMaxCaptionBytes) {
        as.clear();
      } else {
        n_bytes = n_bytes - word.size() + as.size();
        const bool listed = std::any_of(out.mappings.begin(), out.mappings.end(),
                                        [&](const WordMapping& m) { return m.word == word; });
        if (!listed) out.mappings.push_back({word, as});
      }
    }
    const bool phrase = as.find(' ') != std::string::npos;  // its words are known
    if (as.empty() || (!phrase && !known_.count(as))) {
      if (std::find(out.unknown.begin(), out.unknown.end(), word) == out.unknown.end()) out.unknown.push_back(word);
      as = word;
    }
    out.text += (out.text.empty() ? "" : " ") + as;
  }
  return out;
}

}  // namespace hitmm
