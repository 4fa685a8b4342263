#include <ATen/ATen.h>

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"

namespace hitmm {
namespace {

constexpr int kMaxJoints = 10000;
constexpr long kMaxFrames = 10000000;
constexpr int kMaxChannelsPerJoint = 6;
constexpr double kPi = 3.14159265358979323846;

struct Token {
  std::string_view text;
  long line;
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Splits on whitespace; LF, CRLF and a lone CR each end a line.
std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  long line = 1;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n' || (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++line;
    if (is_space(c)) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    tokens.push_back({text.substr(start, i - start), line});
  }
  return tokens;
}

// A token for an error message: printable characters only, at most 40 of them, quoted.
std::string printable(std::string_view text) {
  std::string out = "'";
  for (size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (text.size() > 40) out += "...";
  return out + "'";
}

// Parses a whole token as a decimal number (locale-independent); false if it is not one.
bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == end;
}

bool parse_count(std::string_view text, long limit, long& value) {
  if (text.empty() || text.size() > 18) return false;
  value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  return value <= limit;
}

bool parse_channel(std::string_view name, BvhChannel& channel) {
  static const std::pair<std::string_view, BvhChannel> kNames[] = {
      {"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition},
      {"Zposition", BvhChannel::Zposition}, {"Xrotation", BvhChannel::Xrotation},
      {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      channel = value;
      return true;
    }
  }
  return false;
}

// A JOINT/ROOT or End Site block whose closing brace has not been read yet.
struct OpenBlock {
  int joint;  // the joint, or for an End Site the joint it ends
  bool end_site;
  long line;
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;
};

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string source)
      : tokens_(tokenize(text)), source_(std::move(source)) {}

  BvhData parse() {
    if (tokens_.empty()) throw FormatError(source_ + ": empty file");
    BvhData data;
    parse_hierarchy(data);
    parse_motion_header(data);
    parse_motion_rows(data);
    return data;
  }

 private:
  [[noreturn]] void fail(long line, const std::string& message) const {
    throw FormatError(source_ + ":" + std::to_string(line) + ": " + message);
  }
  long last_line() const { return tokens_.back().line; }
  bool at_end() const { return pos_ >= tokens_.size(); }
  const Token& next(const std::string& expected) {
    if (at_end()) fail(last_line(), "unexpected end of file, expected " + expected);
    return tokens_[pos_++];
  }
  // Index one past the last token on the same line as token `i`.
  size_t line_end(size_t i) const {
    size_t end = i;
    while (end < tokens_.size() && tokens_[end].line == tokens_[i].line) ++end;
    return end;
  }
  // The values of an OFFSET or CHANNELS line end at the line's end or at a '}' on that line.
  size_t values_end(size_t keyword) const {
    const size_t end = line_end(keyword);
    size_t i = keyword + 1;
    while (i < end && tokens_[i].text != "}") ++i;
    return i;
  }
  double number(const Token& token, const std::string& what) const {
    double value = 0.0;
    if (!parse_double(token.text, value)) {
      fail(token.line, "expected a number for " + what + ", found " + printable(token.text));
    }
    if (!std::isfinite(value)) fail(token.line, what + " is not finite: " + printable(token.text));
    return value;
  }
  double motion_value(const Token& token, long row) const {
    double value = 0.0;
    if (parse_double(token.text, value) && std::isfinite(value)) return value;
    return number(token, "a value in motion row " + std::to_string(row + 1));
  }
  std::string joint_label(const BvhData& data, const OpenBlock& block) const {
    const std::string name = printable(data.joints[block.joint].name);
    return block.end_site ? "the End Site of joint " + name : "joint " + name;
  }

  void parse_hierarchy(BvhData& data) {
    const Token& first = tokens_[pos_++];
    if (first.text != "HIERARCHY") {
      fail(first.line, "missing HIERARCHY: the file starts with " + printable(first.text));
    }
    std::vector<OpenBlock> stack;
    while (true) {
      if (at_end()) {
        if (!stack.empty()) {
          fail(last_line(), "unbalanced braces: end of file inside " +
                                joint_label(data, stack.back()) + " opened at line " +
                                std::to_string(stack.back().line));
        }
        fail(last_line(), "missing MOTION section");
      }
      const Token& token = tokens_[pos_];
      if (token.text == "MOTION") {
        finish_hierarchy(data, stack, token);
        return;
      }
      if (stack.empty()) {
        if (token.text != "ROOT") {
          fail(token.line, "expected ROOT or MOTION, found " + printable(token.text));
        }
        open_joint(data, stack);
      } else {
        parse_block_item(data, stack, token);
      }
    }
  }

  void finish_hierarchy(const BvhData& data, const std::vector<OpenBlock>& stack,
                        const Token& token) {
    if (!stack.empty()) {
      fail(token.line, "unbalanced braces: MOTION inside " + joint_label(data, stack.back()) +
                           " opened at line " + std::to_string(stack.back().line) +
                           " (missing '}')");
    }
    if (data.joints.empty()) fail(token.line, "HIERARCHY has no ROOT joint");
    ++pos_;
  }

  void parse_block_item(BvhData& data, std::vector<OpenBlock>& stack, const Token& token) {
    OpenBlock& top = stack.back();
    if (token.text == "}") {
      close_block(data, stack);
    } else if (token.text == "OFFSET") {
      parse_offset(data, top);
    } else if (top.end_site) {
      fail(token.line, "expected OFFSET or '}' in " + joint_label(data, top) + ", found " +
                           printable(token.text));
    } else if (token.text == "CHANNELS") {
      parse_channels(data, top);
    } else if (token.text == "JOINT") {
      require_header(data, top, token);
      open_joint(data, stack);
    } else if (token.text == "End") {
      require_header(data, top, token);
      open_end_site(data, stack);
    } else if (token.text == "ROOT") {
      fail(token.line, "ROOT inside " + joint_label(data, top) + " (missing '}'?)");
    } else {
      fail(token.line, "unexpected " + printable(token.text) + " in " + joint_label(data, top));
    }
  }

  void require_header(const BvhData& data, OpenBlock& top, const Token& token) const {
    if (!top.has_offset || !top.has_channels) {
      fail(token.line,
           joint_label(data, top) + " needs OFFSET and CHANNELS before " + printable(token.text));
    }
    top.has_children = true;
  }

  void open_joint(BvhData& data, std::vector<OpenBlock>& stack) {
    const Token& keyword = tokens_[pos_++];
    const size_t end = line_end(pos_ - 1);
    std::string name;
    while (pos_ < end && tokens_[pos_].text != "{") {
      if (!name.empty()) name += ' ';
      name += tokens_[pos_++].text;
    }
    if (name.empty()) fail(keyword.line, std::string(keyword.text) + " without a name");
    expect_open_brace(std::string(keyword.text) + " " + printable(name));
    if (static_cast<int>(data.joints.size()) >= kMaxJoints) {
      fail(keyword.line, "more than " + std::to_string(kMaxJoints) + " joints");
    }
    BvhJoint joint;
    joint.name = name;
    joint.parent = stack.empty() ? -1 : stack.back().joint;
    data.joints.push_back(std::move(joint));
    stack.push_back({static_cast<int>(data.joints.size()) - 1, false, keyword.line});
  }

  void open_end_site(BvhData& data, std::vector<OpenBlock>& stack) {
    const Token& keyword = tokens_[pos_++];
    const Token& site = next("'Site' after 'End'");
    if (site.text != "Site") {
      fail(site.line, "expected 'Site' after 'End', found " + printable(site.text));
    }
    expect_open_brace("End Site");
    BvhJoint& joint = data.joints[stack.back().joint];
    if (joint.has_end_site) {
      fail(keyword.line, "joint " + printable(joint.name) + " has a second End Site");
    }
    joint.has_end_site = true;
    stack.push_back({stack.back().joint, true, keyword.line});
  }

  void expect_open_brace(const std::string& after) {
    const Token& brace = next("'{' after " + after);
    if (brace.text != "{") {
      fail(brace.line, "expected '{' after " + after + ", found " + printable(brace.text));
    }
  }

  void close_block(const BvhData& data, std::vector<OpenBlock>& stack) {
    const Token& brace = tokens_[pos_++];
    const OpenBlock& top = stack.back();
    if (!top.has_offset) fail(brace.line, joint_label(data, top) + " has no OFFSET");
    if (!top.end_site && !top.has_channels) {
      fail(brace.line, joint_label(data, top) + " has no CHANNELS");
    }
    stack.pop_back();
  }

  void parse_offset(BvhData& data, OpenBlock& top) {
    const Token& keyword = tokens_[pos_++];
    if (top.has_offset) fail(keyword.line, "second OFFSET in " + joint_label(data, top));
    if (top.has_children) {
      fail(keyword.line, "OFFSET after a child of " + joint_label(data, top));
    }
    const size_t end = values_end(pos_ - 1);
    if (end - pos_ != 3) {
      fail(keyword.line, "OFFSET needs 3 values, found " + std::to_string(end - pos_));
    }
    BvhJoint& joint = data.joints[top.joint];
    std::array<double, 3>& offset = top.end_site ? joint.end_site : joint.offset;
    for (int axis = 0; axis < 3; ++axis) offset[axis] = number(tokens_[pos_++], "OFFSET");
    top.has_offset = true;
  }

  void parse_channels(BvhData& data, OpenBlock& top) {
    const Token& keyword = tokens_[pos_++];
    if (top.has_channels) fail(keyword.line, "second CHANNELS in " + joint_label(data, top));
    if (top.has_children) {
      fail(keyword.line, "CHANNELS after a child of " + joint_label(data, top));
    }
    const size_t end = values_end(pos_ - 1);
    long count = 0;
    if (pos_ == end || !parse_count(tokens_[pos_].text, kMaxChannelsPerJoint, count)) {
      fail(keyword.line,
           "the CHANNELS count must be an integer from 0 to 6, found " +
               (pos_ == end ? std::string("nothing") : printable(tokens_[pos_].text)));
    }
    ++pos_;
    if (static_cast<long>(end - pos_) != count) {
      fail(keyword.line, "CHANNELS says " + std::to_string(count) + " but lists " +
                             std::to_string(end - pos_) + " channel names");
    }
    BvhJoint& joint = data.joints[top.joint];
    for (; pos_ < end; ++pos_) add_channel(joint, tokens_[pos_]);
    joint.channel_start = data.n_channels;
    data.n_channels += static_cast<int>(count);
    top.has_channels = true;
  }

  void add_channel(BvhJoint& joint, const Token& token) const {
    BvhChannel channel{};
    if (!parse_channel(token.text, channel)) {
      fail(token.line, "unknown channel name " + printable(token.text));
    }
    for (const BvhChannel seen : joint.channels) {
      if (seen == channel) fail(token.line, "channel " + printable(token.text) + " listed twice");
    }
    joint.channels.push_back(channel);
  }

  void parse_motion_header(BvhData& data) {
    const Token& frames_key = next("'Frames:'");
    if (frames_key.text != "Frames:") {
      fail(frames_key.line, "expected 'Frames:', found " + printable(frames_key.text));
    }
    const Token& frames = next("the number of frames");
    long n_frames = 0;
    if (!parse_count(frames.text, kMaxFrames, n_frames)) {
      fail(frames.line, "'Frames:' must be a non-negative integer of at most " +
                            std::to_string(kMaxFrames) + ", found " + printable(frames.text));
    }
    data.n_frames = static_cast<int>(n_frames);
    const Token& frame_key = next("'Frame Time:'");
    const Token& time_key = next("'Frame Time:'");
    if (frame_key.text != "Frame" || time_key.text != "Time:") {
      fail(frame_key.line, "expected 'Frame Time:', found " + printable(frame_key.text));
    }
    const Token& time = next("the frame time");
    double frame_time = 0.0;
    if (!parse_double(time.text, frame_time) || !std::isfinite(frame_time) || frame_time <= 0.0) {
      fail(time.line, "'Frame Time:' must be a positive number, found " + printable(time.text));
    }
    data.frame_time = frame_time;
    if (!at_end() && tokens_[pos_].line == time.line) {
      fail(time.line, "unexpected " + printable(tokens_[pos_].text) + " after the frame time");
    }
  }

  void parse_motion_rows(BvhData& data) {
    const size_t total = static_cast<size_t>(data.n_frames) * static_cast<size_t>(data.n_channels);
    data.motion.reserve(std::min(total, tokens_.size() - pos_));
    long row = 0;
    while (!at_end()) {
      const size_t end = line_end(pos_);
      const long line = tokens_[pos_].line;
      if (row >= data.n_frames) {
        fail(line, "more motion rows than 'Frames: " + std::to_string(data.n_frames) + "'");
      }
      const size_t found = end - pos_;
      if (found != static_cast<size_t>(data.n_channels)) {
        fail(line, "expected " + std::to_string(data.n_channels) + " values in motion row " +
                       std::to_string(row + 1) + ", found " + std::to_string(found));
      }
      for (; pos_ < end; ++pos_) data.motion.push_back(motion_value(tokens_[pos_], row));
      ++row;
    }
    if (row < data.n_frames && data.n_channels > 0) {
      fail(last_line(), "truncated: 'Frames: " + std::to_string(data.n_frames) + "' but only " +
                            std::to_string(row) + " motion rows");
    }
  }

  std::vector<Token> tokens_;
  std::string source_;
  size_t pos_ = 0;
};

using Mat3 = std::array<double, 9>;  // row-major
using Vec3 = std::array<double, 3>;

Mat3 mat_mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      for (int col = 0; col < 3; ++col) c[r * 3 + col] += a[r * 3 + k] * b[k * 3 + col];
    }
  }
  return c;
}

Vec3 mat_apply(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

Mat3 axis_rotation(int axis, double degrees) {
  const double radians = degrees * kPi / 180.0;
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  switch (axis) {
    case 0:
      return {1, 0, 0, 0, c, -s, 0, s, c};
    case 1:
      return {c, 0, s, 0, 1, 0, -s, 0, c};
    default:
      return {c, -s, 0, s, c, 0, 0, 0, 1};
  }
}

// Rejects a hand-built BvhData whose indices would reach outside its arrays.
void check_consistent(const BvhData& data) {
  if (data.n_frames < 0 || data.n_channels < 0) {
    throw InvalidArgument("BvhData: n_frames and n_channels must be non-negative");
  }
  const size_t expected = static_cast<size_t>(data.n_frames) * static_cast<size_t>(data.n_channels);
  if (data.motion.size() != expected) {
    throw InvalidArgument("BvhData: motion has " + std::to_string(data.motion.size()) +
                          " values, expected n_frames * n_channels = " + std::to_string(expected));
  }
  for (size_t j = 0; j < data.joints.size(); ++j) {
    const BvhJoint& joint = data.joints[j];
    if (joint.parent < -1 || joint.parent >= static_cast<int>(j)) {
      throw InvalidArgument("BvhData: joint '" + joint.name + "' has parent " +
                            std::to_string(joint.parent) + ", which does not precede it");
    }
    if (joint.channel_start < 0 ||
        joint.channel_start + static_cast<long>(joint.channels.size()) > data.n_channels) {
      throw InvalidArgument("BvhData: the channels of joint '" + joint.name +
                            "' lie outside a motion row");
    }
  }
  const double elements = 3.0 * data.n_frames * static_cast<double>(data.joints.size());
  if (elements > static_cast<double>(1L << 30)) {
    throw InvalidArgument("BvhData: too many frames times joints for global positions");
  }
}

// Local rotation and translation of one joint in one frame, from its OFFSET and its channels.
void local_transform(const BvhJoint& joint, const double* row, Mat3& rotation, Vec3& translation) {
  rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  translation = joint.offset;
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    const double value = row[joint.channel_start + static_cast<long>(c)];
    const int kind = static_cast<int>(joint.channels[c]);
    if (kind < 3) {
      translation[kind] += value;
    } else {
      rotation = mat_mul(rotation, axis_rotation(kind - 3, value));
    }
  }
}

}  // namespace

int BvhData::find_joint(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

at::Tensor BvhData::global_positions() const {
  check_consistent(*this);
  const int64_t n_joints_here = static_cast<int64_t>(joints.size());
  at::Tensor out = at::empty({n_frames, n_joints_here, 3}, at::kDouble);
  double* dst = out.data_ptr<double>();
  std::vector<Mat3> global_rotation(joints.size());
  std::vector<Vec3> global_position(joints.size());
  for (int f = 0; f < n_frames; ++f) {
    const double* row = motion.data() + static_cast<size_t>(f) * static_cast<size_t>(n_channels);
    for (size_t j = 0; j < joints.size(); ++j) {
      Mat3 rotation;
      Vec3 translation;
      local_transform(joints[j], row, rotation, translation);
      const int parent = joints[j].parent;
      if (parent < 0) {
        global_rotation[j] = rotation;
        global_position[j] = translation;
      } else {
        global_rotation[j] = mat_mul(global_rotation[parent], rotation);
        const Vec3 moved = mat_apply(global_rotation[parent], translation);
        for (int a = 0; a < 3; ++a) global_position[j][a] = global_position[parent][a] + moved[a];
      }
      for (int a = 0; a < 3; ++a) *dst++ = global_position[j][a];
    }
  }
  return out;
}

BvhData parse_bvh(const std::string& text, const std::string& source_name) {
  return BvhParser(text, source_name).parse();
}

BvhData read_bvh(const std::string& path) { return parse_bvh(read_file(path, file_limits::bvh), path); }

}  // namespace hitmm
