#include "hitmm/data/contact_specs.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/text_lines.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

// Non-empty lines of a file, without a trailing '\r'.
std::vector<std::string> lines_of(const std::string& path) { return nonempty_lines(read_file(path, file_limits::text_list)); }

int64_t parse_integer(const std::string& cell, const std::string& path, const std::string& line) {
  size_t used = 0;
  int64_t value = 0;
  try {
    value = std::stoll(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size()) {
    throw FormatError(path + ": '" + cell + "' is not an integer in line '" + line + "'");
  }
  return value;
}

ContactRow parse_contact(const std::vector<std::string>& c, const std::string& path, const std::string& line) {
  ContactRow row;
  row.kind = c[1];
  row.joint_a = static_cast<int>(parse_integer(c[2], path, line));
  row.joint_b = static_cast<int>(parse_integer(c[3], path, line));
  row.first = parse_integer(c[4], path, line);
  row.last = parse_integer(c[5], path, line);
  for (int j : {row.joint_a, row.joint_b}) {
    if (j < 0 || j >= n_joints) {
      throw FormatError(path + ": joint " + std::to_string(j) + " is not allowed (joints are 0-21) in line '" + line +
                        "'");
    }
  }
  if (row.first < 0 || row.last < row.first) {
    throw FormatError(path + ": frames [" + c[4] + ", " + c[5] + "] are not allowed (0 <= first <= last) in line '" +
                      line + "'");
  }
  return row;
}

using PairKey = std::pair<int, int>;

// What one kind's clips show, before it becomes a spec.
struct KindSamples {
  std::map<PairKey, std::vector<double>> heights;    // contact-point heights over contact frames
  std::map<PairKey, std::vector<double>> gaps;       // joint-to-joint distances over contact frames
  std::map<PairKey, std::vector<double>> durations;  // frames per clip
  std::map<std::vector<PairKey>, int64_t> patterns;
  std::vector<double> onsets, pelvis;
};

void add_clip(KindSamples& k, const at::Tensor& joints, const std::vector<ContactRow>& rows) {
  const int64_t T = joints.size(1);
  const at::Tensor j = joints.to(at::kDouble).contiguous();
  const auto y = j.select(3, 1);  // [2, T, 22]
  std::map<PairKey, double> frames;
  int64_t first = T;
  for (const ContactRow& r : rows) {
    if (r.first >= T) continue;  // the contact lies beyond the clip as read
    const int64_t last = std::min(r.last, T - 1);
    const auto mid = (y[0].select(1, r.joint_a).slice(0, r.first, last + 1) +
                      y[1].select(1, r.joint_b).slice(0, r.first, last + 1)) * 0.5;  // [n]
    auto& h = k.heights[{r.joint_a, r.joint_b}];
    h.insert(h.end(), mid.data_ptr<double>(), mid.data_ptr<double>() + mid.numel());
    const auto gap = (j[0].select(1, r.joint_a).slice(0, r.first, last + 1) -
                      j[1].select(1, r.joint_b).slice(0, r.first, last + 1)).norm(2, {1}).contiguous();  // [n]
    auto& g = k.gaps[{r.joint_a, r.joint_b}];
    g.insert(g.end(), gap.data_ptr<double>(), gap.data_ptr<double>() + gap.numel());
    frames[{r.joint_a, r.joint_b}] += static_cast<double>(last - r.first + 1);
    first = std::min(first, r.first);
  }
  if (frames.empty()) return;
  std::vector<PairKey> pattern;
  for (const auto& [key, n] : frames) {
    k.durations[key].push_back(n);
    pattern.push_back(key);
  }
  ++k.patterns[pattern];
  k.onsets.push_back(static_cast<double>(first) / static_cast<double>(T));
  const at::Tensor d = pelvis_distances(joints).contiguous();  // [T]
  k.pelvis.push_back(quantile(std::vector<double>(d.data_ptr<double>(), d.data_ptr<double>() + T), 0.5));
}

KindContactSpec make_spec(const std::string& kind, const KindSamples& k) {
  KindContactSpec spec;
  spec.kind = kind;
  std::map<PairKey, int> index;
  for (const auto& [key, heights] : k.heights) {
    PairSpec p;
    p.joint_a = key.first;
    p.joint_b = key.second;
    p.touch_m = touch_distance_m(key.first, key.second, quantile(k.gaps.at(key), 0.5));
    p.height_lo_m = quantile(heights, 0.05) - height_margin_m;
    p.height_hi_m = quantile(heights, 0.95) + height_margin_m;
    const auto& d = k.durations.at(key);
    p.min_frames = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(0.5 * quantile(d, 0.5))));
    p.clips = static_cast<int64_t>(d.size());
    index[key] = static_cast<int>(spec.pairs.size());
    spec.pairs.push_back(p);
  }
  for (const auto& [keys, clips] : k.patterns) {
    ContactPattern pattern;
    for (const PairKey& key : keys) pattern.pairs.push_back(index.at(key));
    pattern.clips = clips;
    spec.patterns.push_back(pattern);
    spec.clips += clips;
  }
  std::stable_sort(spec.patterns.begin(), spec.patterns.end(),
                   [](const ContactPattern& a, const ContactPattern& b) { return a.clips > b.clips; });
  spec.onset_fraction = quantile(k.onsets, 0.5);
  spec.pelvis_distance_m = quantile(k.pelvis, 0.5);
  return spec;
}

std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

}  // namespace

bool is_trunk_joint(int joint) {
  switch (joint) {
    case pelvis: case l_hip: case r_hip: case spine1: case spine2: case spine3: case neck: case l_collar:
    case r_collar: case l_shoulder: case r_shoulder:
      return true;
    default:
      return false;
  }
}

double touch_distance_m(int joint_a, int joint_b, double data_gap_m) {
  const double base = is_trunk_joint(joint_a) && is_trunk_joint(joint_b) ? trunk_touch_m : hand_touch_m;
  return base + std::min(max_surface_gap_m, std::max(0.0, data_gap_m));
}

std::string DataKinds::kind(const std::string& id) const {
  const auto it = kind_of.find(id);
  return it == kind_of.end() ? "unknown" : it->second;
}

DataKinds read_data_kinds(const std::string& root) {
  DataKinds out;
  const fs::path dir(root);
  const std::string kinds_path = (dir / "kinds.tsv").string(), contacts_path = (dir / "contacts.tsv").string();
  if (fs::exists(kinds_path)) {
    for (const auto& line : lines_of(kinds_path)) {
      const auto cells = split_tabs(line);
      if (cells.size() < 2) throw FormatError(kinds_path + ": expected id<TAB>kind, got '" + line + "'");
      out.kind_of[cells[0]] = cells[1];
    }
  }
  if (fs::exists(contacts_path)) {
    for (const auto& line : lines_of(contacts_path)) {
      const auto cells = split_tabs(line);
      if (cells.size() < 6) {
        throw FormatError(contacts_path + ": expected id, kind, joint_a, joint_b, first, last (6 columns), got '" +
                          line + "'");
      }
      out.contacts_of[cells[0]].push_back(parse_contact(cells, contacts_path, line));
    }
  }
  return out;
}

std::map<std::string, KindContactSpec> derive_contact_specs(const std::vector<std::string>& roots) {
  std::map<std::string, KindSamples> samples;
  for (const auto& root : roots) {
    const DataKinds kinds = read_data_kinds(root);
    for (const auto& [id, rows] : kinds.contacts_of) {
      add_clip(samples[rows.front().kind], read_interhuman_joints(root, id), rows);
    }
  }
  std::map<std::string, KindContactSpec> out;
  for (const auto& [kind, k] : samples) {
    if (!k.patterns.empty()) out[kind] = make_spec(kind, k);
  }
  return out;
}

std::string describe_contact_spec(const KindContactSpec& spec) {
  std::string out;
  for (const auto& pattern : spec.patterns) {
    if (!out.empty()) out += " | ";
    for (size_t i = 0; i < pattern.pairs.size(); ++i) {
      const PairSpec& p = spec.pairs[pattern.pairs[i]];
      out += (i ? " + " : "") + std::string(joint_names[p.joint_a]) + "-" + joint_names[p.joint_b] + " " +
             std::to_string(static_cast<int>(std::lround(100 * p.touch_m))) + " cm at " + metres(p.height_lo_m) +
             "-" + metres(p.height_hi_m) + " m for >= " + std::to_string(p.min_frames) + " frames";
    }
    out += " (" + std::to_string(pattern.clips) + " clips)";
  }
  return out;
}

}  // namespace hitmm
