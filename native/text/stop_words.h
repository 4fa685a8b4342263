// English function words (articles, pronouns, prepositions, conjunctions, auxiliaries, numerals,
// single letters): the lexical front end never maps them and never maps a word onto them, since
// WordNet reads many of them as rare nouns ("a" vitamin A, "in" inch, "it" information technology).
#pragma once
#include <string>

namespace hitmm::text_detail {

bool is_stop_word(const std::string& word);

}  // namespace hitmm::text_detail
