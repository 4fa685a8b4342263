#include "hitmm/data/data_stats.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "hitmm/data/contact_specs.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/parallel.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/npy.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

struct P3 {
  double x, y, z;
};
P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dotp(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Closest distance between segments [p0, p1] and [q0, q1].
double segment_distance(P3 p0, P3 p1, P3 q0, P3 q1) {
  const P3 d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
  const double a = dotp(d1, d1), e = dotp(d2, d2), f = dotp(d2, r), c = dotp(d1, r), b = dotp(d1, d2);
  double s = 0, t = 0;
  const double denom = a * e - b * b;
  if (denom > 1e-12) s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
  t = e > 1e-12 ? (b * s + f) / e : 0.0;
  if (t < 0) {
    t = 0;
    s = a > 1e-12 ? std::clamp(-c / a, 0.0, 1.0) : 0.0;
  } else if (t > 1) {
    t = 1;
    s = a > 1e-12 ? std::clamp((b - c) / a, 0.0, 1.0) : 0.0;
  }
  const P3 cp{p0.x + d1.x * s - q0.x - d2.x * t, p0.y + d1.y * s - q0.y - d2.y * t, p0.z + d1.z * s - q0.z - d2.z * t};
  return std::sqrt(dotp(cp, cp));
}

constexpr int kTrunk[6] = {pelvis, spine1, spine2, spine3, neck, head};
constexpr int kFeet[4] = {l_ankle, l_foot, r_ankle, r_foot};

struct Accumulator {
  int64_t clips = 0, frames = 0, captions = 0, slide_samples = 0;
  double slide_sum = 0, pen_max = 0, pen_sum = 0;
  int64_t pen_frames = 0;
  std::vector<int64_t> slide_hist = std::vector<int64_t>(5001, 0);  // 0.01 cm bins, last = overflow
  std::vector<int64_t> lengths = std::vector<int64_t>(11, 0);
  std::map<std::string, KindStats> kinds;
  std::map<std::string, double> contact_sums;
  std::set<std::string> words;
  double handshake_max = -1;
  std::vector<std::string> nonfinite;  // clips whose positions hold NaN or infinity
};

at::Tensor read_positions(const std::string& root, int person, const std::string& id) {
  const auto path = (fs::path(root) / "motions_processed" / ("person" + std::to_string(person + 1)) / (id + ".npy")).string();
  at::Tensor raw = read_npy(path);
  if (raw.dim() != 2 || raw.size(1) < 66 || raw.size(0) < 2) {
    throw FormatError(path + ": expected [T >= 2, >= 66] joint positions, found " + shape_string(raw));
  }
  return zup_to_yup(raw.slice(1, 0, 66).reshape({raw.size(0), n_joints, 3})).contiguous();  // [T, 22, 3]
}

}  // namespace

ClipPhysics measure_clip_physics(const at::Tensor& joints) {
  expect_shape(joints, {2, -1, n_joints, 3}, "joints");
  const int64_t T = joints.size(1);
  if (T < 2) throw InvalidArgument("joints must hold at least 2 frames");
  at::Tensor j = joints.to(at::kDouble).contiguous();
  const double* p = j.data_ptr<double>();
  auto at_ = [p, T](int person, int64_t t, int joint) {
    const double* q = p + ((person * T + t) * n_joints + joint) * 3;
    return P3{q[0], q[1], q[2]};
  };
  ClipPhysics out;
  out.min_pelvis_distance_m = 1e9;
  out.min_trunk_distance_m = 1e9;
  double pen_sum = 0;
  for (int person = 0; person < 2; ++person) {
    at::Tensor contacts = foot_contacts(joints[person]).contiguous();  // [T-1, 4]
    const float* c = contacts.data_ptr<float>();
    for (int64_t t = 0; t + 1 < T; ++t) {
      for (int k = 0; k < 4; ++k) {
        if (c[t * 4 + k] < 0.5f) continue;
        const P3 d = sub(at_(person, t + 1, kFeet[k]), at_(person, t, kFeet[k]));
        out.slide_cm.push_back(100.0 * std::sqrt(d.x * d.x + d.z * d.z));
      }
    }
    for (int64_t t = 0; t < T; ++t) {
      double low = 1e9;
      for (int q = 0; q < n_joints; ++q) low = std::min(low, at_(person, t, q).y);
      const double pen = std::max(0.0, -low) * 100.0;
      out.penetration_max_cm = std::max(out.penetration_max_cm, pen);
      pen_sum += pen;
    }
  }
  out.penetration_mean_cm = pen_sum / (2.0 * T);
  for (int64_t t = 0; t < T; ++t) {
    const P3 d = sub(at_(0, t, pelvis), at_(1, t, pelvis));
    out.min_pelvis_distance_m = std::min(out.min_pelvis_distance_m, std::sqrt(dotp(d, d)));
    for (int s = 0; s + 1 < 6; ++s) {
      for (int u = 0; u + 1 < 6; ++u) {
        out.min_trunk_distance_m = std::min(
            out.min_trunk_distance_m, segment_distance(at_(0, t, kTrunk[s]), at_(0, t, kTrunk[s + 1]),
                                                       at_(1, t, kTrunk[u]), at_(1, t, kTrunk[u + 1])));
      }
    }
  }
  return out;
}

std::vector<double> joint_distances_cm(const at::Tensor& joints, int joint_a, int joint_b, int64_t first,
                                       int64_t last) {
  expect_shape(joints, {2, -1, n_joints, 3}, "joints");
  const int64_t T = joints.size(1);
  if (joint_a < 0 || joint_a >= n_joints || joint_b < 0 || joint_b >= n_joints) {
    throw InvalidArgument("contact joints must be in [0, 21], got " + std::to_string(joint_a) + " and " +
                          std::to_string(joint_b));
  }
  if (first < 0 || last < first || last >= T) {
    throw InvalidArgument("contact frames [" + std::to_string(first) + ", " + std::to_string(last) +
                          "] are not allowed: they must lie in [0, " + std::to_string(T - 1) + "]");
  }
  at::Tensor a = joints[0].select(1, joint_a).slice(0, first, last + 1).to(at::kDouble);  // [n, 3]
  at::Tensor b = joints[1].select(1, joint_b).slice(0, first, last + 1).to(at::kDouble);
  at::Tensor d = at::linalg_vector_norm(a - b, 2, {-1}).contiguous() * 100.0;               // [n]
  return std::vector<double>(d.data_ptr<double>(), d.data_ptr<double>() + d.numel());
}

DataStats compute_data_stats(const std::string& root, int threads) {
  if (threads < 1 || threads > 64) {
    throw InvalidArgument("threads=" + std::to_string(threads) + " is not allowed: it must be in [1, 64]");
  }
  const fs::path dir(root);
  if (!fs::is_directory(dir)) throw IoError(root + ": not a directory");
  const DataKinds data_kinds = read_data_kinds(root);
  std::vector<std::pair<std::string, std::string>> clips;  // id, kind
  for (const auto& [id, kind] : data_kinds.kind_of) clips.emplace_back(id, kind);
  if (clips.empty()) {
    for (const char* split : {"train", "val", "test"}) {
      if (!fs::exists(dir / (std::string(split) + ".txt"))) continue;
      for (const auto& id : read_split(root, split)) clips.emplace_back(id, "unknown");
    }
  }
  if (clips.empty()) throw FormatError(root + ": no clips listed (kinds.tsv or train/val/test.txt)");
  const auto& contacts = data_kinds.contacts_of;
  std::vector<Accumulator> acc(static_cast<size_t>(std::max(1, std::min<int>(threads, static_cast<int>(clips.size())))));
  parallel_for(clips.size(), static_cast<int>(acc.size()), [&](int w, size_t i) {
    Accumulator& A = acc[static_cast<size_t>(w)];
    const auto& [id, kind] = clips[i];
    at::Tensor joints = at::stack({read_positions(root, 0, id), read_positions(root, 1, id)});  // [2, T, 22, 3]
    if (!at::isfinite(joints).all().item<bool>()) {
      A.nonfinite.push_back(id);
      return;
    }
    const int64_t T = joints.size(1);
    const ClipPhysics phys = measure_clip_physics(joints);
    KindStats& K = A.kinds[kind];
    ++K.clips;
    K.min_pelvis_distance_m = std::min(K.min_pelvis_distance_m, phys.min_pelvis_distance_m);
    K.min_trunk_distance_m = std::min(K.min_trunk_distance_m, phys.min_trunk_distance_m);
    for (double s : phys.slide_cm) {
      A.slide_sum += s;
      ++A.slide_hist[std::min<int64_t>(5000, static_cast<int64_t>(s * 100.0))];
    }
    A.slide_samples += static_cast<int64_t>(phys.slide_cm.size());
    A.pen_max = std::max(A.pen_max, phys.penetration_max_cm);
    A.pen_sum += phys.penetration_mean_cm * 2 * T;
    A.pen_frames += 2 * T;
    ++A.clips;
    A.frames += T;
    ++A.lengths[std::min<int64_t>(10, std::max<int64_t>(0, static_cast<int64_t>(std::ceil(T / 30.0)) - 1))];
    auto it = contacts.find(id);
    if (it != contacts.end()) {
      for (const ContactRow& c : it->second) {
        for (double d : joint_distances_cm(joints, c.joint_a, c.joint_b, c.first, std::min(c.last, T - 1))) {
          ++K.contact_frames;
          A.contact_sums[kind] += d;
          K.contact_max_cm = std::max(K.contact_max_cm, d);
          if (kind == "handshake" && c.joint_a == r_wrist && c.joint_b == r_wrist) {
            A.handshake_max = std::max(A.handshake_max, d);
          }
        }
      }
    }
    const auto annots = (dir / "annots" / (id + ".txt")).string();
    if (fs::exists(annots)) {
      for (const auto& caption : read_captions(annots)) {
        ++A.captions;
        std::string word;
        for (char ch : caption + " ") {
          if (std::isalpha(static_cast<unsigned char>(ch))) {
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          } else if (!word.empty()) {
            A.words.insert(word);
            word.clear();
          }
        }
      }
    }
  });

  DataStats out;
  out.length_seconds.assign(11, 0);
  Accumulator total;
  std::map<std::string, double> contact_sums;
  for (const Accumulator& A : acc) {
    out.clips += A.clips;
    out.frames += A.frames;
    out.captions += A.captions;
    total.slide_sum += A.slide_sum;
    total.slide_samples += A.slide_samples;
    for (size_t k = 0; k < A.slide_hist.size(); ++k) total.slide_hist[k] += A.slide_hist[k];
    for (size_t k = 0; k < A.lengths.size(); ++k) out.length_seconds[k] += A.lengths[k];
    total.pen_max = std::max(total.pen_max, A.pen_max);
    total.pen_sum += A.pen_sum;
    total.pen_frames += A.pen_frames;
    total.words.insert(A.words.begin(), A.words.end());
    total.handshake_max = std::max(total.handshake_max, A.handshake_max);
    out.nonfinite_clips.insert(out.nonfinite_clips.end(), A.nonfinite.begin(), A.nonfinite.end());
    for (const auto& [kind, K] : A.kinds) {
      KindStats& O = out.kinds[kind];
      O.clips += K.clips;
      O.min_pelvis_distance_m = std::min(O.min_pelvis_distance_m, K.min_pelvis_distance_m);
      O.min_trunk_distance_m = std::min(O.min_trunk_distance_m, K.min_trunk_distance_m);
      O.contact_frames += K.contact_frames;
      O.contact_max_cm = std::max(O.contact_max_cm, K.contact_max_cm);
    }
    for (const auto& [kind, s] : A.contact_sums) contact_sums[kind] += s;
  }
  for (auto& [kind, K] : out.kinds) {
    if (K.contact_frames > 0) K.contact_mean_cm = contact_sums[kind] / K.contact_frames;
  }
  std::sort(out.nonfinite_clips.begin(), out.nonfinite_clips.end());
  out.vocabulary = static_cast<int64_t>(total.words.size());
  out.slide_samples = total.slide_samples;
  out.slide_mean_cm = total.slide_samples ? total.slide_sum / total.slide_samples : 0.0;
  int64_t seen = 0;
  for (size_t k = 0; k < total.slide_hist.size(); ++k) {
    seen += total.slide_hist[k];
    if (seen >= 0.95 * total.slide_samples) {
      out.slide_p95_cm = (k + 1) * 0.01;
      break;
    }
  }
  out.penetration_max_cm = total.pen_max;
  out.penetration_mean_cm = total.pen_frames ? total.pen_sum / total.pen_frames : 0.0;
  out.handshake_max_cm = total.handshake_max;
  out.contact_specs = derive_contact_specs({root});
  out.action_specs = derive_action_specs({root}, 30.0);  // InterHuman-format folders hold 30 fps
  out.accuracy = ground_truth_accuracy(root, out.contact_specs, threads, out.nonfinite_clips);
  return out;
}

std::vector<StatsCheck> check_data_stats(const DataStats& s, const StatsThresholds& limits) {
  std::vector<StatsCheck> out;
  auto add = [&out](std::string name, double value, double limit) {
    out.push_back({std::move(name), value, limit, value <= limit});
  };
  add("clips with NaN or infinite positions", static_cast<double>(s.nonfinite_clips.size()), 0);
  add("foot sliding in contact, mean (cm/frame)", s.slide_mean_cm, limits.slide_cm);
  add("foot sliding in contact, 95th percentile (cm/frame)", s.slide_p95_cm, limits.slide_cm);
  add("ground penetration, max (cm)", s.penetration_max_cm, limits.penetration_cm);
  if (s.handshake_max_cm >= 0) add("handshake right-hand distance at contact, max (cm)", s.handshake_max_cm, limits.handshake_cm);
  return out;
}

std::string format_data_stats(const DataStats& s, const std::vector<StatsCheck>& checks) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "clips " << s.clips << ", frames " << s.frames << " (" << s.frames / 30.0 / 60.0 << " min at 30 fps)\n";
  o << "\nclips per kind (min pelvis distance m, min trunk distance m, contact frames, contact mean/max cm):\n";
  for (const auto& [kind, K] : s.kinds) {
    o << "  " << kind << std::string(kind.size() < 14 ? 14 - kind.size() : 1, ' ') << K.clips << "  pelvis "
      << K.min_pelvis_distance_m << "  trunk " << K.min_trunk_distance_m;
    if (K.contact_frames > 0) {
      o << "  contact " << K.contact_frames << " frames, " << K.contact_mean_cm << " / " << K.contact_max_cm << " cm";
    }
    o << "\n";
  }
  o << "\nlength histogram (seconds):\n";
  for (size_t k = 0; k < s.length_seconds.size(); ++k) {
    if (s.length_seconds[k] == 0) continue;
    o << "  " << (k + 1 < s.length_seconds.size() ? "(" + std::to_string(k) + ", " + std::to_string(k + 1) + "] s"
                                                  : "> " + std::to_string(k) + " s")
      << "  " << s.length_seconds[k] << "\n";
  }
  if (!s.nonfinite_clips.empty()) {
    o << "\nclips left out, their positions hold NaN or infinity (" << s.nonfinite_clips.size() << "):";
    for (size_t k = 0; k < std::min<size_t>(10, s.nonfinite_clips.size()); ++k) o << " " << s.nonfinite_clips[k];
    o << (s.nonfinite_clips.size() > 10 ? " ...\n" : "\n");
  }
  o << "\ncaptions " << s.captions << ", vocabulary " << s.vocabulary << " words\n";
  o << "foot sliding in contact: mean " << s.slide_mean_cm << " cm/frame, p95 " << s.slide_p95_cm << " cm/frame ("
    << s.slide_samples << " joint-frames)\n";
  o << "ground penetration: max " << s.penetration_max_cm << " cm, mean " << s.penetration_mean_cm << " cm\n";
  if (s.handshake_max_cm >= 0) o << "handshake right-hand distance at contact: max " << s.handshake_max_cm << " cm\n";
  if (!s.accuracy.empty()) {
    o << "\ninteraction accuracy, the ground truth graded against itself (contact: the kind's joints within "
         "5 cm (10 cm trunk to trunk) beyond the data's own gap while touching, at the kind's height, for half "
         "its contact duration):\n"
      << format_accuracy(s.accuracy);
  }
  if (!s.contact_specs.empty()) {
    o << "\ncontact specs (from contacts.tsv):\n";
    for (const auto& [kind, spec] : s.contact_specs) o << "  " << kind << ": " << describe_contact_spec(spec) << "\n";
  }
  if (!s.action_specs.empty()) {
    o << "\naction specs (each person's measure that sets the kind apart; " << action_clips_per_kind
      << " clips per kind):\n";
    for (const auto& [kind, persons] : s.action_specs) {
      o << "  " << kind << ":";
      for (const auto& spec : persons) o << (spec ? "  " + describe_action_spec(*spec) : "");
      o << (persons[0] || persons[1] ? "\n" : "  none\n");
    }
  }
  o << "\nchecks:\n";
  for (const auto& c : checks) {
    o << "  " << (c.pass ? "PASS" : "FAIL") << "  " << c.name << ": " << c.value << " (limit " << c.limit << ")\n";
  }
  return o.str();
}

}  // namespace hitmm
