// The warnings a call collects from the calls it makes (sequences, edits that walk up first).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace hitmm {

// The warnings of `from` that `to` lacks, appended to it in order.
inline void add_new(std::vector<std::string>& to, const std::vector<std::string>& from) {
  for (const auto& w : from) {
    if (std::find(to.begin(), to.end(), w) == to.end()) to.push_back(w);
  }
}

}  // namespace hitmm
