// Clips shared by the generator tests: a few of every kind, generated once per test run.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "hitmm/data/synth.h"

namespace hitmm::test {

constexpr uint64_t kSynthSeed = 20240611;
constexpr int kClipsPerKind = 5;

// kind -> clips with indices 0..kClipsPerKind-1 of that kind under kSynthSeed.
const std::map<std::string, std::vector<SynthClip>>& synth_samples();

}  // namespace hitmm::test
