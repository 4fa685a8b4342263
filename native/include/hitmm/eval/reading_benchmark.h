// `hitmm bench readings`: does the model's text encoder tell the kinds apart from the words users
// type? Each caption's sentence vector (TextEncoder::encode, after the prompt reading) is compared,
// by cosine, with the mean vector of each kind's training captions; a caption is understood when
// the nearest mean is its own kind's. Graded for the in-template captions of a split's clips and,
// when the folder has them, their held-out phrasings (annots_phrasing/), read through WordNet and
// word for word. Text only: no motion is generated, so it runs in seconds, and it bounds what
// generation from those captions can do (the generator sees the text only through this vector).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hitmm {

struct ReadingBenchmarkOptions {
  std::string model_dir;           // empty = the bundled model
  std::string data;                // a folder with kinds.tsv, train.txt and annots/ (hitmm synth's output)
  std::string split = "test_phrasing";  // the clips graded; test_phrasing adds their held-out captions

  void validate() const;  // InvalidArgument naming the field
};

struct ReadingKindRow {
  std::string kind;
  int64_t captions = 0;                       // per column
  double in_template = 0, held_out = 0, held_out_verbatim = 0;  // shares nearest their own kind
  std::string held_out_mistaken_for;          // the kind its read held-out captions are most often taken for
};

struct ReadingBenchmark {
  int64_t kinds = 0, training_captions = 0, captions = 0;
  bool has_held_out = false;
  double in_template = 0, held_out = 0, held_out_verbatim = 0;  // over all captions
  std::vector<ReadingKindRow> rows;  // kinds in alphabetical order
};

ReadingBenchmark benchmark_readings(const ReadingBenchmarkOptions& options);
std::string format_reading_benchmark(const ReadingBenchmark& result);  // one markdown table
std::string reading_benchmark_json(const ReadingBenchmark& result);

}  // namespace hitmm
