// The training data every trainer reads: the same split of several folders, merged.
#pragma once
#include <iostream>
#include <string>
#include <vector>

#include "hitmm/data/interhuman_dataset.h"

namespace hitmm {

// The `split` of every folder, merged in order; with skip_bad, bad clips (NaN, wrong shapes,
// unreadable) are skipped, listed in problems() and each named on `warnings` ("warning: <root>:
// skipped clip <id>: <reason>"), otherwise the first is an error naming it. A split left with no
// clip is a FormatError giving the first reason.
InterHumanDataset load_training_data(const std::vector<std::string>& roots, const std::string& split,
                                     bool skip_bad = true, std::ostream& warnings = std::cerr);

}  // namespace hitmm
