// Writing a generated dataset in InterHuman's layout, clips on several threads.
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/data/synth.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/parallel.h"
#include "synth_math.h"

namespace hitmm {

namespace {

std::string clip_id(int64_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(i));
  return buf;
}

void check_options(const SynthOptions& o) {
  if (o.clips < 1 || o.clips > 1000000) {
    throw InvalidArgument("clips=" + std::to_string(o.clips) + " is not allowed: it must be in [1, 1000000]");
  }
  if (o.threads < 1 || o.threads > 64) {
    throw InvalidArgument("threads=" + std::to_string(o.threads) + " is not allowed: it must be in [1, 64]");
  }
  const auto& known = synth_kinds();
  for (const auto& k : o.kinds) {
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InvalidArgument("kinds: '" + k + "' is not known: use one of " + list);
    }
  }
}

}  // namespace

SynthSummary write_synth_dataset(const std::string& root, const SynthOptions& options) {
  check_options(options);
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(root) / "annots_phrasing", ec);
  if (ec) throw IoError(root + ": cannot create the output directory (" + ec.message() + ")");
  const int64_t n = options.clips;
  // Splits: a seeded shuffle of the ids, 85 / 5 / 10 %.
  std::vector<int64_t> ids(n);
  for (int64_t i = 0; i < n; ++i) ids[i] = i;
  synth::Rng rng(synth::splitmix64(options.seed ^ 0x5B117D47A5ULL));
  for (int64_t i = n - 1; i > 0; --i) std::swap(ids[i], ids[rng() % static_cast<uint64_t>(i + 1)]);
  const int64_t n_val = n * 5 / 100, n_test = n * 10 / 100, n_train = n - n_val - n_test;
  std::vector<char> is_test(n, 0);
  for (int64_t k = n_train + n_val; k < n; ++k) is_test[ids[k]] = 1;
  namespace fs = std::filesystem;
  const fs::path dir(root);
  std::vector<std::string> kinds(n), contacts(n);
  std::vector<int64_t> frames(n, 0);
  parallel_for(static_cast<size_t>(n), static_cast<int>(std::min<int64_t>(options.threads, n)), [&](int, size_t item) {
    const auto i = static_cast<int64_t>(item);
    const std::string kind = synth_kind_for(options.kinds, i);
    SynthClip clip = synth_clip(kind, options.seed, i);
    const std::string id = clip_id(i);
    write_interhuman_clip(root, id, clip.interaction, clip.captions);
    if (is_test[i]) {
      std::string text;
      for (const auto& c : clip.heldout_captions) text += c + "\n";
      write_file_atomic((dir / "annots_phrasing" / (id + ".txt")).string(), text);
    }
    kinds[i] = id + "\t" + kind + "\n";
    for (const SynthContact& c : clip.contacts) {
      contacts[i] += id + "\t" + kind + "\t" + std::to_string(c.joint_a) + "\t" + std::to_string(c.joint_b) +
                     "\t" + std::to_string(c.first) + "\t" + std::to_string(c.last) + "\n";
    }
    frames[i] = clip.interaction.n_frames();
  });

  auto list = [&](int64_t from, int64_t to) {
    std::vector<int64_t> part(ids.begin() + from, ids.begin() + to);
    std::sort(part.begin(), part.end());
    std::string text;
    for (int64_t i : part) text += clip_id(i) + "\n";
    return text;
  };
  write_file_atomic((dir / "train.txt").string(), list(0, n_train));
  write_file_atomic((dir / "val.txt").string(), list(n_train, n_train + n_val));
  write_file_atomic((dir / "test.txt").string(), list(n_train + n_val, n));
  write_file_atomic((dir / "test_phrasing.txt").string(), list(n_train + n_val, n));
  write_file_atomic((dir / "ignore_list.txt").string(), "");
  std::string kinds_text, contacts_text;
  for (int64_t i = 0; i < n; ++i) {
    kinds_text += kinds[i];
    contacts_text += contacts[i];
  }
  write_file_atomic((dir / "kinds.tsv").string(), kinds_text);
  write_file_atomic((dir / "contacts.tsv").string(), contacts_text);

  SynthSummary summary;
  summary.clips = n;
  for (int64_t f : frames) summary.frames += f;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace hitmm
