// The training data every trainer reads: the same split of several folders, merged.
#pragma once
#include <string>
#include <vector>

#include "hitmm/data/interhuman_dataset.h"

namespace hitmm {

// The `split` of every folder, merged in order; with skip_bad, bad clips are skipped (and listed
// in problems()), otherwise the first is an error naming it.
InterHumanDataset load_training_data(const std::vector<std::string>& roots, const std::string& split,
                                     bool skip_bad = true);

}  // namespace hitmm
