#include "hitmm/model/transition_splice.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/model/crossover.h"
#include "model_checks.h"

namespace hitmm {

namespace {

void check_arguments(const at::Tensor& tokens, const at::Tensor& lengths, double prob, const char* what) {
  expect_tokens(tokens, "tokens");
  if (!(prob >= 0.0 && prob <= 1.0)) {
    throw InvalidArgument(std::string(what) + " probability must be in [0, 1], got " + std::to_string(prob));
  }
  expect_lengths(lengths, tokens.size(0), tokens.size(1) / 2);
}

// The row that lends row i its tokens: the next one (cyclically) with the same person order and at
// least min_length tokens per person; i itself when there is none. order [B] bool, n [B] lengths.
int64_t donor_row(int64_t i, const at::TensorAccessor<bool, 1>& order, const at::TensorAccessor<int64_t, 1>& n,
                  int64_t min_length) {
  const int64_t batch = n.size(0);
  int64_t j = (i + 1) % batch;
  while (j != i && (order[j] != order[i] || n[j] < min_length)) j = (j + 1) % batch;
  return j;
}

}  // namespace

SplicedTokens splice_transitions(const at::Tensor& tokens, const at::Tensor& lengths, const at::Tensor& swap,
                                 const at::Generator& generator, double prob) {
  check_arguments(tokens, lengths, prob, "splice");
  const int64_t batch = tokens.size(0), length = tokens.size(1);
  SplicedTokens out{tokens.clone(), at::zeros({batch, length}, at::kBool)};
  if (prob <= 0.0 || batch < 2) return out;
  auto draws = at::rand({batch, 3}, generator, at::TensorOptions().dtype(at::kDouble));  // [B, 3]: use, size, side
  auto d = draws.accessor<double, 2>();
  auto n = lengths.accessor<int64_t, 1>();
  auto order = swap.defined() ? swap.to(at::kBool) : at::zeros({batch}, at::kBool);
  auto o = order.accessor<bool, 1>();
  for (int64_t i = 0; i < batch; ++i) {
    if (d[i][0] >= prob || n[i] < 2) continue;
    const int64_t j = donor_row(i, o, n, 1);
    if (j == i) continue;
    const int64_t c = std::min({std::max<int64_t>(1, std::llround((0.15 + 0.35 * d[i][1]) * n[i])), n[i] - 1, n[j]});
    const int64_t own = n[i] - c;
    auto row = out.tokens[i];
    if (d[i][2] < 0.5) {  // the other sample's last c tokens, then the start of this one
      row.slice(0, 0, 2 * c).copy_(tokens[j].slice(0, 2 * (n[j] - c), 2 * n[j]));
      row.slice(0, 2 * c, 2 * n[i]).copy_(tokens[i].slice(0, 0, 2 * own));
      out.region[i].slice(0, 2 * c, 2 * n[i]).fill_(true);
    } else {  // the end of this one, then the other sample's first c tokens
      row.slice(0, 0, 2 * own).copy_(tokens[i].slice(0, 2 * c, 2 * n[i]));
      row.slice(0, 2 * own, 2 * n[i]).copy_(tokens[j].slice(0, 0, 2 * c));
      out.region[i].slice(0, 0, 2 * own).fill_(true);
    }
  }
  return out;
}

SplicedTokens swap_partners(const at::Tensor& tokens, const at::Tensor& lengths, const at::Tensor& swap,
                            const at::Generator& generator, double prob) {
  check_arguments(tokens, lengths, prob, "partner swap");
  const int64_t batch = tokens.size(0), length = tokens.size(1);
  SplicedTokens out{tokens.clone(), at::zeros({batch, length}, at::kBool)};
  if (prob <= 0.0 || batch < 2) return out;
  auto draws = at::rand({batch, 4}, generator, at::TensorOptions().dtype(at::kDouble));  // [B, 4]: use, person, size, start
  auto d = draws.accessor<double, 2>();
  auto n = lengths.accessor<int64_t, 1>();
  auto order = swap.defined() ? swap.to(at::kBool) : at::zeros({batch}, at::kBool);
  auto o = order.accessor<bool, 1>();
  for (int64_t i = 0; i < batch; ++i) {
    if (d[i][0] >= prob) continue;
    const int64_t j = donor_row(i, o, n, n[i]);
    if (j == i) continue;
    const int64_t kept = d[i][1] < 0.5 ? 0 : 1, other = 1 - kept;  // places on the timeline
    const int64_t size = std::clamp<int64_t>(std::llround((0.3 + 0.7 * d[i][2]) * n[i]), 1, n[i]);
    const int64_t start = std::min<int64_t>(n[i] - size, static_cast<int64_t>(d[i][3] * static_cast<double>(n[i] - size + 1)));
    auto row = out.tokens[i].slice(0, 0, 2 * n[i]).view({n[i], 2});  // [time, place]
    row.select(1, other).copy_(tokens[j].slice(0, 0, 2 * n[i]).view({n[i], 2}).select(1, other));
    out.region[i].slice(0, 0, 2 * n[i]).view({n[i], 2}).select(1, kept).slice(0, start, start + size).fill_(true);
  }
  return out;
}

}  // namespace hitmm
