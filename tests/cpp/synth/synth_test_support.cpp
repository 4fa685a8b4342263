#include "synth_test_support.h"

namespace hitmm::test {

const std::map<std::string, std::vector<SynthClip>>& synth_samples() {
  static const std::map<std::string, std::vector<SynthClip>> samples = [] {
    std::map<std::string, std::vector<SynthClip>> out;
    for (const auto& kind : synth_kinds()) {
      for (int i = 0; i < kClipsPerKind; ++i) out[kind].push_back(synth_clip(kind, kSynthSeed, i));
    }
    return out;
  }();
  return samples;
}

}  // namespace hitmm::test
