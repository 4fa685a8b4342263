#include "hitmm/train/train_data.h"

#include <ostream>

namespace hitmm {

InterHumanDataset load_training_data(const std::vector<std::string>& roots, const std::string& split,
                                     bool skip_bad, std::ostream& warnings) {
  InterHumanDataset merged;
  for (size_t i = 0; i < roots.size(); ++i) {
    DatasetOptions o;
    o.root = roots[i];
    o.split = split;
    o.skip_bad = skip_bad;
    o.warnings = &warnings;
    auto part = InterHumanDataset::load(o);
    if (i == 0) {
      merged = std::move(part);
    } else {
      merged.append(part);
    }
  }
  return merged;
}

}  // namespace hitmm
