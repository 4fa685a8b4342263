#include "hitmm/eval/sequence_benchmark.h"

#include <ATen/ATen.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "evaluation_phases.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/sequence.h"

namespace hitmm {

namespace {

// VmRSS or VmHWM of this process in MB (0 where /proc is not there).
double status_mb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) {
      std::istringstream s(line.substr(field.size() + 1));
      double kb = 0;
      s >> kb;
      return kb / 1024.0;
    }
  }
  return 0.0;
}

SequenceOptions sequence_of(const SequenceBenchmarkOptions& o, double length) {
  SequenceOptions s;
  s.seed = o.seed;
  s.sampling = o.sampling;
  const auto count = static_cast<int64_t>(std::ceil(length / o.segment_seconds - 1e-9));
  for (int64_t i = 0; i < count; ++i) {
    const double left = length - static_cast<double>(i) * o.segment_seconds;
    s.segments.push_back({o.texts[static_cast<size_t>(i) % o.texts.size()], std::min(o.segment_seconds, left)});
  }
  return s;
}

}  // namespace

void SequenceBenchmarkOptions::validate() const {
  if (lengths.empty()) throw InvalidArgument("lengths: give at least one length in seconds");
  for (double l : lengths) {
    if (!std::isfinite(l) || l <= 0) throw InvalidArgument("lengths: " + std::to_string(l) + " is not > 0 seconds");
  }
  if (!std::isfinite(segment_seconds) || segment_seconds < 1.0) {
    throw InvalidArgument("segment_seconds = " + std::to_string(segment_seconds) + " is not allowed: >= 1");
  }
  if (texts.empty()) throw InvalidArgument("texts: give at least one prompt");
}

std::vector<SequenceBenchmarkRow> benchmark_sequences(const SequenceBenchmarkOptions& o) {
  o.validate();
  const Pipeline pipeline = Pipeline::load(o.model_dir);
  std::vector<SequenceBenchmarkRow> rows;
  for (double length : o.lengths) {
    const SequenceOptions s = sequence_of(o, length);
    const auto t0 = std::chrono::steady_clock::now();
    const Interaction made = generate_sequence(pipeline, s).interactions.front();
    SequenceBenchmarkRow row;
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.length_s = length;
    row.segments = static_cast<int64_t>(s.segments.size());
    row.frames = made.n_frames();
    row.seconds_per_second = row.seconds / (static_cast<double>(made.n_frames()) / made.fps);
    row.rss_mb = status_mb("VmRSS");
    row.peak_rss_mb = status_mb("VmHWM");
    double seams = 0;
    for (size_t i = 1; i < made.segments.size(); ++i) {
      seams += evaluation::seam_ratio(made.joints, made.segments[i].first, made.segments[i].end);
    }
    row.seam_jerk_ratio = made.segments.size() > 1 ? seams / static_cast<double>(made.segments.size() - 1) : 1.0;
    if (rows.empty()) row.deterministic = generate_sequence(pipeline, s).interactions.front().joints.equal(made.joints);
    rows.push_back(row);
  }
  return rows;
}

std::string format_sequence_benchmark(const std::vector<SequenceBenchmarkRow>& rows) {
  std::ostringstream out;
  out << "| Length (s) | Segments | Frames | Wall (s) | s per generated s | RSS / peak (MB) | Seam jerk ratio |\n"
         "|---|---|---|---|---|---|---|\n";
  char line[256];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof(line), "| %.0f | %lld | %lld | %.2f | %.3f | %.0f / %.0f | %.2f |\n", r.length_s,
                  static_cast<long long>(r.segments), static_cast<long long>(r.frames), r.seconds,
                  r.seconds_per_second, r.rss_mb, r.peak_rss_mb, r.seam_jerk_ratio);
    out << line;
  }
  if (!rows.empty()) out << "same seed twice, " << rows.front().length_s << " s: " << (rows.front().deterministic ? "identical" : "DIFFERENT") << "\n";
  return out.str();
}

}  // namespace hitmm
