// The Markdown summary of the benchmark results folder (see bench_summary.cpp).
#pragma once
#include <string>

namespace hitmm::cli {

// Writes <results_dir>/summary.md from the results found there; returns its path.
std::string write_bench_summary(const std::string& results_dir);

}  // namespace hitmm::cli
