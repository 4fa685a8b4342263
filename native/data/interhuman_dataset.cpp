#include "hitmm/data/interhuman_dataset.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <ATen/ATen.h>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> read_id_list(const std::string& path) {
  std::istringstream in(read_file(path, file_limits::text_list));
  std::vector<std::string> ids;
  for (std::string line; std::getline(in, line);) {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    line.erase(0, line.find_first_not_of(" \t"));
    if (!line.empty()) ids.push_back(line);
  }
  return ids;
}

std::string person_file(const DatasetOptions& options, int person, const std::string& id) {
  return (fs::path(options.root) / "motions_processed" / ("person" + std::to_string(person)) /
          (id + ".npy")).string();
}

// Joints and rotations as the features need them: the root's rotation is not recovered (the
// 262-d vector holds none), which keeps loading fast.
ClipData read_clip(const DatasetOptions& options, const std::string& id) {
  RawPerson a = read_interhuman_person(person_file(options, 1, id), false);
  RawPerson b = read_interhuman_person(person_file(options, 2, id), false);
  const int64_t T = a.positions.size(0);
  if (b.positions.size(0) != T) {
    throw FormatError("person1 has " + std::to_string(T) + " frames, person2 " +
                      std::to_string(b.positions.size(0)));
  }
  if (T < options.min_frames) {
    throw FormatError(std::to_string(T) + " frames is too short (at least " +
                      std::to_string(options.min_frames) + " are needed)");
  }
  ClipData clip;
  clip.id = id;
  clip.joints = at::stack({a.positions, b.positions});     // [2, T, 22, 3]
  clip.joints.select(-1, 1).sub_(clip.joints.select(-1, 1).min());
  clip.rotations = at::stack({a.rotations, b.rotations});  // [2, T, 22, 4]
  clip.captions = read_captions((fs::path(options.root) / captions_folder(options.split) / (id + ".txt")).string());
  return clip;
}

}  // namespace

std::string captions_folder(const std::string& split) {
  return split == "test_phrasing" ? "annots_phrasing" : "annots";
}

std::vector<std::string> read_split(const std::string& root, const std::string& split) {
  if (split == "all") {
    std::vector<std::string> ids;
    for (const char* s : {"train", "val", "test"}) {
      auto part = read_split(root, s);
      ids.insert(ids.end(), part.begin(), part.end());
    }
    return ids;
  }
  if (split != "train" && split != "val" && split != "test" && split != "test_phrasing") {
    throw InvalidArgument("split '" + split + "' is not allowed: use train, val, test, test_phrasing or all");
  }
  return read_id_list((fs::path(root) / (split + ".txt")).string());
}

InterHumanDataset InterHumanDataset::load(const DatasetOptions& options) {
  if (options.min_frames < 2) throw InvalidArgument("min_frames must be >= 2");
  InterHumanDataset data;
  data.options_ = options;
  std::set<std::string> ignored;
  const auto ignore_path = fs::path(options.root) / "ignore_list.txt";
  if (fs::exists(ignore_path)) {
    for (auto& id : read_id_list(ignore_path.string())) ignored.insert(id);
  }
  for (const auto& id : read_split(options.root, options.split)) {
    if (options.max_clips >= 0 && static_cast<int64_t>(data.clips_.size()) >= options.max_clips) break;
    if (ignored.count(id)) continue;
    try {
      data.clips_.push_back(read_clip(options, id));
    } catch (const Error& e) {
      const std::string message = "clip " + id + ": " + e.what();
      if (!options.skip_bad) {
        if (dynamic_cast<const IoError*>(&e)) throw IoError(message);
        throw FormatError(message);
      }
      data.problems_.push_back(message);
      if (options.warnings) *options.warnings << "warning: " << options.root << ": skipped " << message << "\n";
    }
  }
  if (data.clips_.empty()) {
    std::string why;
    if (!data.problems_.empty()) {
      why = ": all " + std::to_string(data.problems_.size()) + " were refused, the first because " + data.problems_[0];
    }
    throw FormatError(options.root + ": the " + options.split + " split holds no usable clips" + why);
  }
  return data;
}

void InterHumanDataset::append(const InterHumanDataset& other) {
  clips_.insert(clips_.end(), other.clips_.begin(), other.clips_.end());
  problems_.insert(problems_.end(), other.problems_.begin(), other.problems_.end());
}

Normalizer InterHumanDataset::fit_normalizer(FeatureSpace space) const {
  at::Tensor sum = at::zeros({n_feature_dims}, at::kDouble);
  at::Tensor sum_sq = at::zeros({n_feature_dims}, at::kDouble);
  int64_t count = 0;
  for (const auto& clip : clips_) {
    auto pair = encode_pair(clip.joints, clip.rotations);
    auto f = at::cat({to_space(pair.person1, space), to_space(pair.person2, space)}, 0)
                 .to(at::kDouble);  // [2(T-1), 262]
    sum += f.sum(0);
    sum_sq += f.pow(2).sum(0);
    count += f.size(0);
  }
  auto mean = sum / static_cast<double>(count);
  auto var = (sum_sq / static_cast<double>(count) - mean.pow(2)).clamp_min(0.0);
  return Normalizer(mean, var.sqrt());
}

}  // namespace hitmm
