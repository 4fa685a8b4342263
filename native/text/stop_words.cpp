#include "stop_words.h"

#include <string_view>
#include <unordered_set>

namespace hitmm::text_detail {

bool is_stop_word(const std::string& word) {
  static const std::unordered_set<std::string_view> words = {
      // articles, determiners, quantifiers
      "a", "an", "the", "this", "that", "these", "those", "each", "every", "either", "neither", "both",
      "some", "any", "no", "all", "another", "other", "such", "what", "which", "whose", "few", "many",
      "much", "more", "most", "less", "least", "several", "own", "same",
      // numerals
      "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "first", "second",
      "third", "once", "twice",
      // pronouns
      "i", "me", "my", "mine", "myself", "we", "us", "our", "ours", "ourselves", "you", "your", "yours",
      "yourself", "yourselves", "he", "him", "his", "himself", "she", "her", "hers", "herself", "it",
      "its", "itself", "they", "them", "their", "theirs", "themselves", "who", "whom", "someone",
      "somebody", "something", "anyone", "anybody", "anything", "everyone", "everybody", "everything",
      "nobody", "nothing", "one's",
      // prepositions and particles
      "about", "above", "across", "after", "against", "along", "among", "around", "as", "at", "before",
      "behind", "below", "beneath", "beside", "besides", "between", "beyond", "by", "despite", "down",
      "during", "except", "for", "from", "in", "inside", "into", "like", "near", "of", "off", "on",
      "onto", "out", "outside", "over", "past", "per", "since", "than", "through", "throughout", "till",
      "to", "toward", "towards", "under", "underneath", "until", "up", "upon", "via", "with", "within",
      "without",
      // conjunctions
      "and", "or", "but", "nor", "so", "yet", "if", "then", "because", "while", "whereas", "although",
      "though", "unless", "whether", "when", "where", "whenever", "wherever", "how", "why",
      // auxiliaries and copulas
      "am", "is", "are", "was", "were", "be", "been", "being", "have", "has", "had", "having", "do",
      "does", "did", "doing", "will", "would", "shall", "should", "can", "could", "may", "might", "must",
      // adverbs of degree, negation, place and time that carry no motion
      "not", "very", "too", "also", "just", "only", "even", "still", "again", "here", "there", "now",
      "always", "never", "ever", "quite", "rather", "really",
      // single letters (what is left of "person's", "i.e.")
      "b", "c", "d", "e", "f", "g", "h", "j", "k", "l", "m", "n", "o", "p", "q", "r", "s", "t", "u", "v",
      "w", "x", "y", "z"};
  return words.count(word) > 0;
}

}  // namespace hitmm::text_detail
