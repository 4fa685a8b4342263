#include "hitmm/data/modifier_bench.h"

#include <ATen/ATen.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/text_lines.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"
#include "synth_captions.h"
#include "synth_math.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

using synth::V3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One clip's joints as doubles: at(p, t, j).
struct Track {
  std::vector<double> data;
  int64_t T = 0;
  explicit Track(const at::Tensor& joints) {
    expect_shape(joints, {2, -1, n_joints, 3}, "joints");
    T = joints.size(1);
    at::Tensor j = joints.to(at::kDouble).contiguous();
    data.assign(j.data_ptr<double>(), j.data_ptr<double>() + j.numel());
  }
  V3 at(int p, int64_t t, int joint) const {
    const double* q = data.data() + ((p * T + t) * n_joints + joint) * 3;
    return {q[0], q[1], q[2]};
  }
};

std::vector<double> moving_average(const std::vector<double>& x, int half) {
  std::vector<double> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    double s = 0;
    int n = 0;
    for (int k = -half; k <= half; ++k) {
      const int64_t j = static_cast<int64_t>(i) + k;
      if (j < 0 || j >= static_cast<int64_t>(x.size())) continue;
      s += x[j];
      ++n;
    }
    out[i] = s / n;
  }
  return out;
}

// Local maxima whose prominence is at least `prominence` and whose value is at least `floor`.
int count_peaks(const std::vector<double>& x, double prominence, double floor = -1e9) {
  int count = 0;
  const int64_t n = static_cast<int64_t>(x.size());
  for (int64_t i = 1; i + 1 < n; ++i) {
    if (!(x[i] > x[i - 1] && x[i] >= x[i + 1]) || x[i] < floor) continue;
    double left = x[i], right = x[i];
    for (int64_t j = i - 1; j >= 0 && x[j] <= x[i]; --j) left = std::min(left, x[j]);
    for (int64_t j = i + 1; j < n && x[j] <= x[i]; ++j) {
      if (x[j] == x[i] && j > i + 1) break;
      right = std::min(right, x[j]);
    }
    if (x[i] - std::max(left, right) >= prominence) ++count;
  }
  return count;
}

double horizontal(V3 v) { return std::sqrt(v.x * v.x + v.z * v.z); }

// The wrist swing around its own slow course (95th percentile over frames), larger wrist.
double wrist_swing(const Track& k) {
  double best = 0;
  for (int w : {l_wrist, r_wrist}) {
    std::vector<double> x[3];
    for (int64_t t = 0; t < k.T; ++t) {
      const V3 v = k.at(0, t, w) - k.at(0, t, pelvis);
      x[0].push_back(v.x);
      x[1].push_back(v.y);
      x[2].push_back(v.z);
    }
    std::vector<double> r(k.T, 0.0);
    for (auto& c : x) {
      const auto slow = moving_average(c, 7);
      for (int64_t t = 0; t < k.T; ++t) r[t] += (c[t] - slow[t]) * (c[t] - slow[t]);
    }
    for (auto& v : r) v = std::sqrt(v);
    std::sort(r.begin(), r.end());
    best = std::max(best, r[static_cast<size_t>(0.95 * (r.size() - 1))]);
  }
  return best;
}

std::vector<double> head_lead(const Track& k) {
  std::vector<double> out;
  for (int64_t t = 0; t < k.T; ++t) out.push_back(horizontal(k.at(0, t, head) - k.at(0, t, pelvis)));
  return out;
}

double amplitude_measure(const std::string& kind, const Track& k) {
  if (kind == "wave" || kind == "handshake" || kind == "pat_shoulder" || kind == "converse" || kind == "quarrel") {
    return wrist_swing(k);
  }
  if (kind == "bow" || kind == "bow_together" || kind == "punch") {
    const auto lead = head_lead(k);
    return *std::max_element(lead.begin(), lead.end()) - lead.front();
  }
  if (kind == "push") {
    double best = 0;
    for (int64_t t = 0; t < k.T; ++t) best = std::max(best, horizontal(k.at(1, t, pelvis) - k.at(1, 0, pelvis)));
    return best;
  }
  if (kind == "kick") {
    double best = 0;
    for (int64_t t = 0; t < k.T; ++t) best = std::max({best, k.at(0, t, l_ankle).y, k.at(0, t, r_ankle).y});
    return best - std::min(k.at(0, 0, l_ankle).y, k.at(0, 0, r_ankle).y);
  }
  if (kind == "celebrate") {
    double best = 0;
    for (int64_t t = 0; t < k.T; ++t) best = std::max(best, k.at(0, t, pelvis).y);
    return best - k.at(0, 0, pelvis).y;
  }
  return kNaN;
}

double repeat_count(const std::string& kind, const Track& k) {
  if (kind == "punch") {
    int best = 0;
    for (int side = 0; side < 2; ++side) {
      std::vector<double> reach;
      for (int64_t t = 0; t < k.T; ++t) reach.push_back(synth::norm(k.at(0, t, side == 0 ? l_wrist : r_wrist) - k.at(0, t, side == 0 ? l_shoulder : r_shoulder)));
      best = std::max(best, count_peaks(moving_average(reach, 1), 0.12));
    }
    return best;
  }
  if (kind == "pat_shoulder") {
    int best = 0;
    for (int w : {l_wrist, r_wrist}) {
      std::vector<double> height;
      for (int64_t t = 0; t < k.T; ++t) {
        const double near = std::min(synth::norm(k.at(0, t, w) - k.at(1, t, l_shoulder)),
                                     synth::norm(k.at(0, t, w) - k.at(1, t, r_shoulder)));
        if (near < 0.15) height.push_back(k.at(0, t, w).y);
      }
      best = std::max(best, count_peaks(height, 0.005));
    }
    return best;
  }
  if (kind == "bow_together") return count_peaks(moving_average(head_lead(k), 2), 0.06);
  if (kind == "celebrate") {
    std::vector<double> y;
    for (int64_t t = 0; t < k.T; ++t) y.push_back(k.at(0, t, pelvis).y);
    return count_peaks(y, 0.04, y.front() + 0.03);
  }
  if (kind == "pat_a_cake") {
    std::vector<double> near;
    for (int64_t t = 0; t < k.T; ++t) {
      near.push_back(-std::min(synth::norm(k.at(0, t, r_wrist) - k.at(1, t, l_wrist)),
                               synth::norm(k.at(0, t, l_wrist) - k.at(1, t, r_wrist))));
    }
    return count_peaks(near, 0.08, -0.08);
  }
  return kNaN;
}

// The joint in the active person's own frame (pelvis origin, hips' facing): x left, y up, z forward.
V3 body_local(const Track& k, int64_t t, int joint) {
  const V3 left = synth::normalized(synth::flat(k.at(0, t, l_hip) - k.at(0, t, r_hip)));
  const V3 fwd = synth::cross(left, V3{0, 1, 0});
  const V3 v = k.at(0, t, joint) - k.at(0, t, pelvis);
  return {synth::dot(v, left), v.y, synth::dot(v, fwd)};
}

// How far the joint gets from where it started, in the person's own frame (metres).
double excursion(const Track& k, int joint) {
  const V3 start = body_local(k, 0, joint);
  double best = 0;
  for (int64_t t = 1; t < k.T; ++t) best = std::max(best, synth::norm(body_local(k, t, joint) - start));
  return best;
}

double head_pitch(const Track& k) {
  double s = 0;
  for (int64_t t = 0; t < k.T; ++t) {
    const V3 left = k.at(0, t, l_hip) - k.at(0, t, r_hip);
    const V3 fwd = synth::normalized(synth::flat(synth::cross(left, V3{0, 1, 0})));
    const V3 v = k.at(0, t, head) - k.at(0, t, neck);
    s += std::atan2(synth::dot(v, fwd), v.y);
  }
  return s / k.T;
}

double peak_wrist_speed(const Track& k) {
  double best = 0;
  for (int w : {l_wrist, r_wrist}) {
    std::vector<double> v;
    for (int64_t t = 1; t < k.T; ++t) v.push_back(synth::norm(k.at(0, t, w) - k.at(0, t - 1, w)) * 30.0);
    for (double x : moving_average(v, 2)) best = std::max(best, x);
  }
  return best;
}

// The side of the active hand or leg the caption names: 0 left, 1 right, -1 none; `leg` says which limb.
int side_said(const std::string& caption, bool& leg) {
  static const std::regex side(R"(\b(left|right)[ -](hand|fist|arm|palm|knuckles|punch|leg|foot|kick)\b)",
                               std::regex::icase);
  std::smatch m;
  if (!std::regex_search(caption, m, side)) return -1;
  const std::string limb = m[2].str();
  leg = limb == "leg" || limb == "foot" || limb == "kick";
  return (m[1].str()[0] == 'l' || m[1].str()[0] == 'L') ? 0 : 1;
}

struct Groups {
  std::map<std::string, std::vector<double>> a, b;  // kind -> values
  void add(bool in_a, const std::string& kind, double v) {
    if (std::isnan(v)) return;
    (in_a ? a : b)[kind].push_back(v);
  }
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

// Per-kind a / b (or a - b) of the group means, weighted by the smaller group.
ModifierCheck compare(const std::string& modifier, const std::string& measure, const Groups& g, bool ratio,
                      double limit) {
  ModifierCheck c;
  c.modifier = modifier;
  c.measure = measure;
  std::vector<double> all_a, all_b;
  double num = 0, den = 0;
  for (const auto& [kind, va] : g.a) {
    all_a.insert(all_a.end(), va.begin(), va.end());
    auto it = g.b.find(kind);
    if (it == g.b.end()) continue;
    const double w = static_cast<double>(std::min(va.size(), it->second.size()));
    const double ma = mean(va), mb = mean(it->second);
    if (ratio && mb <= 0) continue;
    num += w * (ratio ? ma / mb : ma - mb);
    den += w;
  }
  for (const auto& [kind, vb] : g.b) all_b.insert(all_b.end(), vb.begin(), vb.end());
  c.n_a = static_cast<int64_t>(all_a.size());
  c.n_b = static_cast<int64_t>(all_b.size());
  c.value_a = mean(all_a);
  c.value_b = mean(all_b);
  c.score = den > 0 ? num / den : 0.0;
  c.limit = limit;
  std::ostringstream rule;
  rule << (ratio ? "a/b >= " : "a-b >= ") << limit;
  c.rule = rule.str();
  c.pass = den > 0 && c.score >= limit;
  return c;
}

}  // namespace

std::vector<ModifierClip> load_modifier_clips(const std::string& root, const std::string& captions,
                                              const std::vector<std::string>& ids) {
  const fs::path dir(root);
  const auto kinds_path = dir / "kinds.tsv";
  if (!fs::exists(kinds_path)) throw IoError(kinds_path.string() + ": missing (the bench needs each clip's kind)");
  std::map<std::string, std::string> kind_of;
  std::vector<std::string> order;
  for (const auto& line : nonempty_lines(read_file(kinds_path.string(), file_limits::text_list))) {
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) throw FormatError(kinds_path.string() + ": expected id<TAB>kind, got '" + line + "'");
    kind_of[line.substr(0, tab)] = line.substr(tab + 1);
    order.push_back(line.substr(0, tab));
  }
  std::vector<ModifierClip> out;
  for (const auto& id : ids.empty() ? order : ids) {
    auto it = kind_of.find(id);
    if (it == kind_of.end()) throw FormatError("clip " + id + " has no kind in " + kinds_path.string());
    ModifierClip c;
    c.id = id;
    c.kind = it->second;
    c.caption = read_captions((dir / captions / (id + ".txt")).string()).front();
    c.joints = read_interhuman_clip(root, id).joints;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ModifierCheck> measure_modifiers(const std::vector<ModifierClip>& clips) {
  Groups dur_speed, wrist_speed, amp, shy_head, happy_head, shy_dur, angry_dur, shy_vs_happy, distance;
  int64_t side_n[2] = {0, 0}, side_ok[2] = {0, 0};
  std::map<int, std::pair<int64_t, int64_t>> repeats;  // asked -> (clips, exact)
  std::map<int, double> repeats_sum;
  for (const ModifierClip& c : clips) {
    const Track k(c.joints);
    const synth::MannerSaid m = synth::manner_said(c.kind, c.caption);
    const double seconds = k.T / 30.0;
    if (m.speed != 0 && m.emotion == 0) {
      dur_speed.add(m.speed < 0, c.kind, seconds);
      wrist_speed.add(m.speed > 0, c.kind, peak_wrist_speed(k));
    }
    if (m.amplitude != 0 && m.emotion == 0 && m.speed == 0) amp.add(m.amplitude > 0, c.kind, amplitude_measure(c.kind, k));
    const bool calm = m.emotion == 0 && m.speed == 0 && m.amplitude == 0;
    if (m.emotion == synth::kShy || calm) shy_head.add(m.emotion == synth::kShy, c.kind, head_pitch(k));
    if (m.emotion == synth::kHappy || calm) happy_head.add(calm, c.kind, head_pitch(k));
    if (m.emotion == synth::kShy || calm) shy_dur.add(!calm, c.kind, seconds);
    if (m.emotion == synth::kAngry || calm) angry_dur.add(calm, c.kind, seconds);
    if (m.emotion == synth::kShy || m.emotion == synth::kHappy) shy_vs_happy.add(m.emotion == synth::kShy, c.kind, seconds);
    if (m.distance != 0) {
      distance.add(m.distance > 0, c.kind, synth::norm(synth::flat(k.at(0, 0, pelvis) - k.at(1, 0, pelvis))));
    }
    bool leg = false;
    const int side = side_said(c.caption, leg);
    if (side >= 0) {
      const double l = excursion(k, leg ? l_ankle : l_wrist), r = excursion(k, leg ? r_ankle : r_wrist);
      ++side_n[side];
      if ((side == 0) == (l > r)) ++side_ok[side];
    }
    if (m.repeats > 0) {
      const double n = repeat_count(c.kind, k);
      if (!std::isnan(n)) {
        auto& [total, exact] = repeats[m.repeats];
        ++total;
        if (static_cast<int>(n) == m.repeats) ++exact;
        repeats_sum[m.repeats] += n;
      }
    }
  }
  std::vector<ModifierCheck> out;
  out.push_back(compare("slowly (a) vs quickly (b)", "clip duration (s)", dur_speed, true, 1.25));
  out.push_back(compare("quickly (a) vs slowly (b)", "peak wrist speed (m/s)", wrist_speed, true, 1.25));
  out.push_back(compare("big / hard (a) vs small / gently (b)", "the kind's extent (m)", amp, true, 1.25));
  out.push_back(compare("shyly (a) vs no manner (b)", "head pitch, + down (rad)", shy_head, false, 0.1));
  out.push_back(compare("no manner (a) vs happily (b)", "head pitch, + down (rad)", happy_head, false, 0.04));
  out.push_back(compare("shyly (a) vs no manner (b)", "clip duration (s)", shy_dur, true, 1.15));
  out.push_back(compare("no manner (a) vs angrily (b)", "clip duration (s)", angry_dur, true, 1.1));
  out.push_back(compare("shyly (a) vs happily (b)", "clip duration (s)", shy_vs_happy, true, 1.25));
  out.push_back(compare("from far away (a) vs up close (b)", "pelvis distance, first frame (m)", distance, true, 1.5));
  for (int side = 0; side < 2; ++side) {
    ModifierCheck c;
    c.modifier = side == 0 ? "with the left hand / leg" : "with the right hand / leg";
    c.measure = "named wrist (ankle) moves further from its start";
    c.n_a = side_n[side];
    c.value_a = side_ok[side];
    c.score = side_n[side] ? static_cast<double>(side_ok[side]) / side_n[side] : 0.0;
    c.limit = 0.8;
    c.rule = "share >= 0.8";
    c.pass = side_n[side] > 0 && c.score >= c.limit;
    out.push_back(c);
  }
  for (const auto& [asked, counts] : repeats) {
    ModifierCheck c;
    static const char* const words[] = {"", "once", "twice", "three times", "four times"};
    c.modifier = words[std::min(4, asked)];
    c.measure = "repetitions counted (mean); share exact";
    c.n_a = counts.first;
    c.value_a = repeats_sum[asked] / std::max<int64_t>(1, counts.first);
    c.value_b = asked;
    c.score = counts.first ? static_cast<double>(counts.second) / counts.first : 0.0;
    c.limit = 0.8;
    c.rule = "share >= 0.8";
    c.pass = counts.first > 0 && c.score >= c.limit;
    out.push_back(c);
  }
  return out;
}

std::string format_modifier_checks(const std::vector<ModifierCheck>& checks) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "| modifier | measure | clips a | mean a | clips b | mean b | score | rule | |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : checks) {
    o << "| " << c.modifier << " | " << c.measure << " | " << c.n_a << " | " << c.value_a << " | " << c.n_b << " | "
      << c.value_b << " | " << c.score << " | " << c.rule << " | " << (c.pass ? "PASS" : "FAIL") << " |\n";
  }
  return o.str();
}

}  // namespace hitmm
