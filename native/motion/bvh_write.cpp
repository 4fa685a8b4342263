#include <ATen/ATen.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "hitmm/core/atomic_file.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// Below this cos(Y angle) the Z and X axes coincide (gimbal lock) and X is set to zero.
constexpr double kGimbalCos = 1e-12;

std::string shape_text(at::IntArrayRef sizes) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < sizes.size(); ++i) out << (i ? ", " : "") << sizes[i];
  out << "]";
  return out.str();
}

// Checks the shape against `expected` (-1 = any size) and returns a contiguous float64 CPU copy.
at::Tensor checked_double(const at::Tensor& tensor, const char* name, std::vector<int64_t> expected,
                          const char* expected_text) {
  if (!tensor.defined()) throw InvalidArgument(std::string("write_bvh: ") + name + " is undefined");
  bool ok = tensor.dim() == static_cast<int64_t>(expected.size());
  for (size_t i = 0; ok && i < expected.size(); ++i) {
    ok = expected[i] < 0 || tensor.size(static_cast<int64_t>(i)) == expected[i];
  }
  if (!ok) {
    throw InvalidArgument(std::string("write_bvh: ") + name + " must have shape " + expected_text +
                          ", got " + shape_text(tensor.sizes()));
  }
  if (!at::isFloatingType(tensor.scalar_type())) {
    throw InvalidArgument(std::string("write_bvh: ") + name + " must be a floating-point tensor");
  }
  at::Tensor out = tensor.detach().to(at::kCPU, at::kDouble).contiguous();
  if (!at::isfinite(out).all().item<bool>()) {
    throw InvalidArgument(std::string("write_bvh: ") + name + " contains NaN or infinite values");
  }
  return out;
}

// Z, Y, X angles in degrees with R(q) = Rz * Ry * Rx, for a quaternion (w, x, y, z).
std::array<double, 3> quat_to_euler_zyx(const double* q, int64_t frame, int joint) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm < 1e-8) {
    throw InvalidArgument("write_bvh: rotations[" + std::to_string(frame) + ", " +
                          std::to_string(joint) + "] is a zero quaternion");
  }
  const double w = q[0] / norm, x = q[1] / norm, y = q[2] / norm, z = q[3] / norm;
  const double r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - w * z);
  const double r10 = 2 * (x * y + w * z), r11 = 1 - 2 * (x * x + z * z);
  const double r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x);
  const double r22 = 1 - 2 * (x * x + y * y);
  const double cos_y = std::hypot(r00, r10);
  const double angle_y = std::atan2(-r20, cos_y);
  if (cos_y < kGimbalCos) return {std::atan2(-r01, r11) * kRadToDeg, angle_y * kRadToDeg, 0.0};
  return {std::atan2(r10, r00) * kRadToDeg, angle_y * kRadToDeg, std::atan2(r21, r22) * kRadToDeg};
}

void append_fixed(std::string& out, double value) {
  char buffer[400];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  out.append(buffer, result.ptr);
}

void append_vector(std::string& out, const double* v) {
  for (int a = 0; a < 3; ++a) {
    out += ' ';
    append_fixed(out, v[a]);
  }
}

class BvhWriter {
 public:
  BvhWriter(const at::Tensor& offsets, const at::Tensor& rotations, const at::Tensor& root_pos)
      : offsets_(offsets.data_ptr<double>()),
        rotations_(rotations.data_ptr<double>()),
        root_pos_(root_pos.data_ptr<double>()),
        n_frames_(rotations.size(0)) {
    for (int j = 1; j < n_joints; ++j) children_[joint_parents[j]].push_back(j);
  }

  std::string write(double fps) {
    out_ = "HIERARCHY\n";
    write_joint(0, 0);
    out_ += "MOTION\nFrames: " + std::to_string(n_frames_) + "\nFrame Time: ";
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, 1.0 / fps, std::chars_format::general, 10);
    out_.append(buffer, result.ptr);
    out_ += '\n';
    for (int64_t f = 0; f < n_frames_; ++f) write_frame(f);
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<size_t>(depth), '\t'); }

  void write_joint(int joint, int depth) {
    order_.push_back(joint);
    indent(depth);
    out_ += std::string(joint == 0 ? "ROOT " : "JOINT ") + joint_names[joint] + "\n";
    indent(depth);
    out_ += "{\n";
    indent(depth + 1);
    out_ += "OFFSET";
    const double zero[3] = {0.0, 0.0, 0.0};
    append_vector(out_, joint == 0 ? zero : offsets_ + 3 * joint);
    out_ += '\n';
    indent(depth + 1);
    out_ += joint == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                       : "CHANNELS 3 Zrotation Yrotation Xrotation\n";
    for (const int child : children_[joint]) write_joint(child, depth + 1);
    if (children_[joint].empty()) write_end_site(joint, depth + 1);
    indent(depth);
    out_ += "}\n";
  }

  // A leaf ends half its own bone length further along the bone (5 cm up if the bone is empty).
  void write_end_site(int joint, int depth) {
    const double* offset = offsets_ + 3 * joint;
    const double length =
        std::sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
    const double end[3] = {length > 1e-6 ? 0.5 * offset[0] : 0.0,
                           length > 1e-6 ? 0.5 * offset[1] : 0.05,
                           length > 1e-6 ? 0.5 * offset[2] : 0.0};
    indent(depth);
    out_ += "End Site\n";
    indent(depth);
    out_ += "{\n";
    indent(depth + 1);
    out_ += "OFFSET";
    append_vector(out_, end);
    out_ += '\n';
    indent(depth);
    out_ += "}\n";
  }

  void write_frame(int64_t frame) {
    std::string row;
    for (const int joint : order_) {
      if (joint == 0) append_vector(row, root_pos_ + 3 * frame);
      const double* q = rotations_ + (frame * n_joints + joint) * 4;
      append_vector(row, quat_to_euler_zyx(q, frame, joint).data());
    }
    out_.append(row, 1, std::string::npos);
    out_ += '\n';
  }

  const double* offsets_;
  const double* rotations_;
  const double* root_pos_;
  int64_t n_frames_;
  std::array<std::vector<int>, n_joints> children_;
  std::vector<int> order_;
  std::string out_;
};

}  // namespace

void write_bvh(const std::string& path, const at::Tensor& offsets, const at::Tensor& rotations,
               const at::Tensor& root_pos, double fps) {
  if (!std::isfinite(fps) || fps <= 0.0) {
    throw InvalidArgument("write_bvh: fps must be a positive number, got " + std::to_string(fps));
  }
  const at::Tensor offsets64 = checked_double(offsets, "offsets", {n_joints, 3}, "[22, 3]");
  const at::Tensor rotations64 =
      checked_double(rotations, "rotations", {-1, n_joints, 4}, "[T, 22, 4]");
  const int64_t n_frames = rotations64.size(0);
  const at::Tensor root64 = checked_double(root_pos, "root_pos", {n_frames, 3},
                                           ("[T, 3] with T = " + std::to_string(n_frames)).c_str());
  write_file_atomic(path, BvhWriter(offsets64, rotations64, root64).write(fps));
}

}  // namespace hitmm
