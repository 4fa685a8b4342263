// Reading an InterHuman-format folder (real InterHuman, or made by `hitmm synth`, or the CMU
// split) for training: splits, ignore list, captions, lengths, and the normaliser statistics.
//
//   <root>/{train,val,test}.txt, <root>/ignore_list.txt (optional): one clip id per line
//   <root>/motions_processed/person{1,2}/<id>.npy, <root>/annots/<id>.txt
//   <root>/test_phrasing.txt + <root>/annots_phrasing/<id>.txt (optional, from `hitmm synth`): the
//   test clips with held-out captions, read as the split test_phrasing
//
// Clips are held in memory as joints and local rotations; features are made per sample (after
// cropping, mirroring and swapping) by hitmm/data/augment.h.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/motion/normalizer.h"
#include "hitmm/motion/root_relative.h"

namespace hitmm {

struct DatasetOptions {
  std::string root;
  std::string split = "train";   // train | val | test | test_phrasing | all (train + val + test)
  int64_t min_frames = 15;       // clips with fewer frames are refused (or skipped)
  bool skip_bad = false;         // skip and report bad clips instead of stopping at the first
  int64_t max_clips = -1;        // read at most this many clips of the split (-1: all)
  std::ostream* warnings = nullptr;  // with skip_bad: "warning: <root>: skipped clip <id>: <why>" each
};

struct ClipData {
  std::string id;
  at::Tensor joints;                  // [2, T, 22, 3] float32, one world frame, floor at y = 0
  at::Tensor rotations;               // [2, T, 22, 4] local quaternions
  std::vector<std::string> captions;  // at least one
  int64_t n_frames() const { return joints.size(1); }
};

class InterHumanDataset {
 public:
  // Reads every clip of the split. A bad clip (missing file, too short, no captions, wrong shape,
  // NaN or infinity) raises FormatError / IoError naming the clip, or with skip_bad is skipped,
  // listed in problems() and named on options.warnings. A split left with no clip is a
  // FormatError giving the first clip's reason.
  static InterHumanDataset load(const DatasetOptions& options);

  size_t size() const { return clips_.size(); }
  const ClipData& clip(size_t i) const { return clips_.at(i); }
  const std::vector<ClipData>& clips() const { return clips_; }
  // "clip <id>: <what was wrong>" for every clip skipped with skip_bad.
  const std::vector<std::string>& problems() const { return problems_; }
  const DatasetOptions& options() const { return options_; }

  // Adds the clips (and problems) of another dataset, e.g. the CMU split to the procedural one.
  void append(const InterHumanDataset& other);

  // Per-dimension statistics of the 262-d features of both persons (person 2 in person 1's frame)
  // over every clip, without augmentation.
  // Statistics of both persons' features in `space` over every clip.
  Normalizer fit_normalizer(FeatureSpace space = FeatureSpace::absolute) const;

 private:
  DatasetOptions options_;
  std::vector<ClipData> clips_;
  std::vector<std::string> problems_;
};

// The folder a split's captions are read from: annots_phrasing for test_phrasing, annots otherwise.
std::string captions_folder(const std::string& split);
// The ids of a split list (blank lines ignored); IoError when the list is missing.
std::vector<std::string> read_split(const std::string& root, const std::string& split);

}  // namespace hitmm
