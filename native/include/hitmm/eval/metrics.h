// The metrics of InterGen's evaluation protocol, on evaluator embeddings (eval/evaluator.h), and
// the 20-repetition summary every figure is reported with.
//
//   text, motion [N, E] (row i of each belongs together)
//   r_precision: the texts in shuffled batches of `batch_size` (the remainder dropped); for each
//                text, its distances to every motion of its batch; top-k = the fraction of texts
//                whose own motion is among the k nearest.
//   mm_dist:     the mean distance between a text and its own motion.
//   fid:         the Frechet distance between Gaussians fitted to two sets of motion embeddings.
//   diversity:   the mean distance of `pairs` random pairs of motions (InterGen: 300).
//   mmodality:   groups [K, G, E], G generations of each of K texts: the mean distance of `pairs`
//                random pairs within a group (InterGen: 10 pairs, 30 generations, 100 texts).
// Distances are Euclidean. Randomness comes only from the generator passed in.
#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

std::array<double, 3> r_precision(const at::Tensor& text, const at::Tensor& motion, int64_t batch_size,
                                  std::mt19937_64& rng);
double mm_dist(const at::Tensor& text, const at::Tensor& motion);
double fid(const at::Tensor& reference, const at::Tensor& sample);
double diversity(const at::Tensor& motion, int64_t pairs, std::mt19937_64& rng);
double mmodality(const at::Tensor& groups, int64_t pairs, std::mt19937_64& rng);

// mean +- 1.96 * std / sqrt(n), std over the n values (divided by n, as InterGen's numpy.std).
struct MeanCi {
  double mean = 0.0;
  double ci95 = 0.0;
};
MeanCi mean_ci(const std::vector<double>& values);
// "0.712±0.004" with `digits` decimals.
std::string format_mean_ci(const MeanCi& value, int digits = 3);

}  // namespace hitmm
