// How a prompt was read: the words the model reads, the words read as others (WordNet,
// lexical_front_end.h) and the words it does not know. Part of every generation's result.
#pragma once
#include <string>
#include <vector>

namespace hitmm {

struct WordMapping {
  std::string word;  // as the tokenizer split it ("embrace")
  std::string as;    // the vocabulary word it is read as ("hug")
};

struct PromptReading {
  std::string text;                   // the words the model reads, joined by single spaces
  std::vector<WordMapping> mappings;  // each mapped word once, in the order of the text
  std::vector<std::string> unknown;   // words left unknown ([UNK]), each once, in order

  bool changed() const { return !mappings.empty() || !unknown.empty(); }
  // "\"two old friends hug warmly\" (embrace -> hug; unknown: old)"; just the quoted text when
  // nothing was mapped or unknown.
  std::string describe() const;
};

}  // namespace hitmm
