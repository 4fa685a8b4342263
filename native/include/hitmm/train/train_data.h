// Helpers every trainer shares: merged data folders, the optimizer's learning rate.
#pragma once
#include <string>
#include <vector>

#include <torch/optim/adamw.h>

#include "hitmm/data/interhuman_dataset.h"

namespace hitmm {

// The `split` of every folder, merged in order; bad clips are skipped (and listed in problems()).
InterHumanDataset load_training_data(const std::vector<std::string>& roots, const std::string& split);

void set_learning_rate(torch::optim::AdamW& optimizer, double lr);

}  // namespace hitmm
