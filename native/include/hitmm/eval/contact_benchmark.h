// `hitmm bench contacts`: does a model make the contact its prompts name? For each prompt and
// seed an interaction is generated and its defining contact measured (interaction_accuracy.h)
// with the spec of the prompt's kind, taken from data folders (the model does not know kinds):
// the kind given, or else the data's kind whose captions share most words with the prompt.
// Printed per prompt: the contact rate over the seeds, the best-frame distance (median, p90),
// the pelvis-to-pelvis distance (median over seeds of each interaction's median) beside the
// data's. Not a test: it prints and records.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/sample/mask_sampler.h"

namespace hitmm {

struct ContactBenchmarkOptions {
  std::string model_dir;          // empty = the bundled model
  std::vector<std::string> data;  // folders with kinds.tsv / contacts.tsv; at least one
  std::vector<std::string> texts{"two people shake hands", "two people give each other a high five",
                                 "two people hug each other"};
  std::vector<std::string> kinds; // empty, or one kind per text
  std::vector<uint64_t> seeds{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  double seconds = 0.0;           // 0 = the length estimated from the text
  SamplingOptions sampling;
  bool refine = true;             // the Pipeline's contact refinement (false: --no-refine)
  bool wordnet = true;            // unknown words read through WordNet (false: --no-wordnet)

  void validate() const;          // InvalidArgument naming the field
};

struct ContactBenchmarkRow {
  std::string text, kind;
  double kind_score = 1.0;        // word overlap of the best-matching captions; 1 when given
  bool contact_kind = false;      // the data has contacts for the kind
  std::string spec;               // describe_contact_spec
  int64_t generations = 0;
  double contact_rate = 0.0;
  double best_median_cm = 0.0, best_p90_cm = 0.0;
  double pelvis_median_m = 0.0;
  double data_pelvis_median_m = 0.0;  // the kind's contact clips in the data
  double frames_median = 0.0;
};

std::vector<ContactBenchmarkRow> benchmark_contacts(const ContactBenchmarkOptions& options);
std::string format_contact_benchmark(const std::vector<ContactBenchmarkRow>& rows);
std::string contact_benchmark_json(const std::vector<ContactBenchmarkRow>& rows);

// The kind (kinds.tsv) whose captions share most words with `text`: for each kind, the mean
// Jaccard similarity of the word sets of its 10 best-matching captions. `score` gets it.
std::string kind_for_text(const std::string& text, const std::vector<std::string>& roots, double* score = nullptr);
// "0-9" or "0,3,5-7" -> seeds in the order written; InvalidArgument otherwise.
std::vector<uint64_t> parse_seed_list(const std::string& text);

}  // namespace hitmm
