// The lexical front end: words the model's vocabulary lacks -> the closest words it has, by WordNet.
//
//   "Two old friends embrace warmly."  -> split_words -> for each word:
//     known to the vocabulary, or a stop word          -> kept as it is
//     its lemma is a vocabulary word (morphy)          -> the lemma      ("hugging" -> hug)
//     else a search of the WordNet graph from its synsets (verbs first) -> the nearest vocabulary
//     word within max_cost, or left unknown:
//       cost of a candidate = edges walked
//         + 1 when the synset is not a verb's while the word has verb senses
//         + 1 when a start sense is a verb's of no bodily lexicographer file (body, communication,
//             competition, contact, motion, possession, social): "strikes" as "affects" (emotion)
//         + 1 when the candidate's inflection differs from the word's ("shove" -> "shoves");
//             a noun's number alone costs nothing ("buddy" -> "friends")
//       edges: synonym (same synset) 0; hypernym "@" 1 (at most one on a path); derivationally
//       related "+", verb group "$", similar to "&" 1; hyponym "~" 3 (never after a hypernym: no
//       siblings; a narrower word is another kind: "clasped" is not "hugged", so beyond the
//       default max_cost). Only the senses seen in WordNet's tagged corpus (at least the first) start it.
//       Ties: cheapest; then the start sense (verb, noun, adjective, adverb, each in WordNet's
//       sense order, most frequent first); then the same inflection, a noun's other number,
//       another inflection; then the word the model saw most often in training; then
//       alphabetical order.
//     after an article or a possessive ("a", "the", "their") only its readings other than verbs
//     are searched, when it has any ("a single high five": not the baseball single, a hit; the
//     verbs' extra step above then no longer applies).
//     After a determiner or a number ("the", "another", "two") a kind of person in WordNet
//     (a tagged noun sense with "person" among its hypernyms, at most six levels up) reads as
//     the nearest noun for a person its noun senses reach ("the boy" -> man), else as the
//     vocabulary's word for a person, of the word's number ("another stranger" -> another
//     person, "two dancers" -> two people, not the dancing they do)
//     an adverb the search leaves unknown -> the vocabulary's adverb derived from an adjective
//     of the same cluster: the adjectives they are derived from (WordNet's pertainym "\"), their
//     cluster ("similar to" "&") or an "also see" "^", at most three such steps in all
//     ("sluggishly": sluggish & slow <- "slowly"; "swiftly": swift & fast & quick <- "quickly")
//     an adverb still unknown -> its first sense's definition when that is a phrase of at most
//     three words the vocabulary all has, one of them no stop word ("thrice" -> "three times",
//     "alongside" -> "side by side")
//   -> PromptReading {text: "two old friends hug warmly", mappings: [embrace -> hug],
//                     unknown: [old]}
//
// Proper nouns and acronyms of WordNet (capitalised: "WAVE", "He") and stop words are never
// candidates. Deterministic: the same vocabulary, database and text give the same reading.
// A LexicalFrontEnd is immutable after construction and safe to share across threads.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hitmm/text/prompt_reading.h"
#include "hitmm/text/vocabulary.h"
#include "hitmm/text/wordnet.h"

namespace hitmm {

// The prompt read word for word (no WordNet): its words and those the vocabulary lacks.
// InvalidArgument as tokenize_caption for a caption it refuses.
PromptReading read_verbatim(const Vocabulary& vocabulary, const std::string& text);

struct LexicalOptions {
  int64_t max_cost = 2;  // [0, 4]; beyond it a word stays unknown

  void validate() const;  // InvalidArgument naming max_cost and its range
};

class LexicalFrontEnd {
 public:
  // Lemmatises the vocabulary's words once (morphy), for the search's targets.
  LexicalFrontEnd(const Vocabulary& vocabulary, std::shared_ptr<const WordNet> wordnet,
                  const LexicalOptions& options = {});

  // The prompt read as above. InvalidArgument as tokenize_caption for a caption it refuses;
  // FormatError naming the WordNet file when a line met in the search is malformed. A mapping
  // that would make the text longer than kMaxCaptionBytes is not applied (the word stays unknown).
  PromptReading read(const std::string& text) const;

  // The vocabulary word one word is read as: itself when known or a stop word; "" when unknown;
  // for an adverb, possibly a phrase of vocabulary words (its definition, see above).
  // after_determiner: the word follows a determiner or a number, so a noun is meant when it names
  // a kind of person. after_article: it follows an article or a possessive, so it is no verb.
  std::string map_word(const std::string& word, bool after_determiner = false, bool after_article = false) const;

 private:
  struct Form {
    std::string word;        // the vocabulary word ("pushes")
    std::string inflection;  // relative to the lemma it is filed under ("s")
    int64_t count = 0;       // training count
  };

  // The word for a person of the word's number when it is a kind of person, else "".
  std::string person_word(const std::string& word) const;
  // The nearest vocabulary word from these readings' senses (the graph search above), or "".
  std::string search(const std::vector<Lemma>& lemmas) const;
  // An adverb of manner the search cannot place, by the adjectives it is derived from: the
  // vocabulary's adverb whose adjective shares the cluster, or "".
  std::string adverb_word(const std::vector<Lemma>& lemmas) const;
  // An adverb's short definition made of vocabulary words ("three times"), or "".
  std::string definition_phrase(const std::vector<Lemma>& lemmas) const;

  struct AdverbKey {
    std::string word;  // the vocabulary's adverb ("slowly")
    int64_t steps = 0;  // from its adjective: 0 the adjective, 1 its cluster, 2 an "also see"
    int64_t count = 0;
  };

  std::shared_ptr<const WordNet> wordnet_;
  LexicalOptions options_;
  std::unordered_set<std::string> known_;
  std::unordered_map<std::string, std::vector<Form>> forms_;  // lemma -> vocabulary words
  std::unordered_map<SynsetId, std::vector<AdverbKey>, SynsetIdHash> adverbs_;  // adjective -> adverbs
  std::optional<SynsetId> person_;  // WordNet's synset for a person, when it has one
  std::string person_singular_;      // the vocabulary's "person", "" when it lacks it
  std::string person_plural_;        // its "people" (or "persons"), "" when it lacks both
};

}  // namespace hitmm
