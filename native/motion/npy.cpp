#include "hitmm/motion/npy.h"

#include <ATen/ATen.h>

#include <cstring>
#include <string_view>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the .npy io assumes a little-endian host");

namespace hitmm {
namespace {

constexpr std::string_view kMagic = "\x93NUMPY";
constexpr size_t kMaxHeaderLength = 1 << 20;
constexpr size_t kMaxDims = 64;
constexpr int64_t kMaxDim = int64_t{1} << 48;

struct NpyHeader {
  size_t item_size = 0;  // 4 for '<f4', 8 for '<f8'
  std::vector<int64_t> shape;
};

std::string shape_text(const std::vector<int64_t>& shape, bool any_for_negative = false) {
  std::string out = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) out += ", ";
    out += any_for_negative && shape[i] < 0 ? "any" : std::to_string(shape[i]);
  }
  return out + (shape.size() == 1 ? ",)" : ")");
}

// Parses the Python dict literal of a .npy header: {'descr': ..., 'fortran_order': ..., 'shape':
// ...}.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  NpyHeader parse() {
    skip_space();
    expect('{', "the header dict");
    bool seen_descr = false, seen_order = false, seen_shape = false;
    NpyHeader header;
    while (true) {
      skip_space();
      if (consume('}')) break;
      const std::string key = parse_string("a header key");
      skip_space();
      expect(':', "after the key '" + key + "'");
      skip_space();
      if (key == "descr") {
        mark_seen(seen_descr, key);
        header.item_size = parse_descr();
      } else if (key == "fortran_order") {
        mark_seen(seen_order, key);
        if (parse_bool()) {
          fail("Fortran order (fortran_order: True) is not supported; save in C order");
        }
      } else if (key == "shape") {
        mark_seen(seen_shape, key);
        header.shape = parse_shape();
      } else {
        fail("unknown header key '" + key + "'");
      }
      skip_space();
      if (!consume(',') && peek() != '}') fail("expected ',' or '}' in the header dict");
    }
    skip_space();
    if (pos_ != text_.size()) fail("unexpected text after the header dict");
    if (!seen_descr || !seen_order || !seen_shape) {
      fail("the header needs the keys 'descr', 'fortran_order' and 'shape'");
    }
    return header;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw FormatError(path_ + ": bad .npy header: " + message);
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c, const std::string& where) {
    if (!consume(c)) fail(std::string("expected '") + c + "' for " + where);
  }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  void mark_seen(bool& seen, const std::string& key) const {
    if (seen) fail("key '" + key + "' appears twice");
    seen = true;
  }

  std::string parse_string(const std::string& what) {
    const char quote = peek();
    if (quote != '\'' && quote != '"') fail("expected a quoted string for " + what);
    ++pos_;
    const size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos) fail("unterminated string in " + what);
    std::string value(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return value;
  }

  size_t parse_descr() {
    const std::string descr = parse_string("'descr'");
    if (descr == "<f4") return 4;
    if (descr == "<f8") return 8;
    if (descr == ">f4" || descr == ">f8") {
      fail("big-endian dtype '" + descr + "' is not supported (only '<f4' and '<f8')");
    }
    fail("unsupported dtype '" + descr + "' (only '<f4' and '<f8')");
  }

  bool parse_bool() {
    if (text_.substr(pos_, 4) == "True") {
      pos_ += 4;
      return true;
    }
    if (text_.substr(pos_, 5) == "False") {
      pos_ += 5;
      return false;
    }
    fail("'fortran_order' must be True or False");
  }

  int64_t parse_dim() {
    if (peek() < '0' || peek() > '9') fail("a shape entry is not a non-negative integer");
    int64_t value = 0;
    while (peek() >= '0' && peek() <= '9') {
      value = value * 10 + (text_[pos_++] - '0');
      if (value > kMaxDim) fail("a shape entry is too large");
    }
    return value;
  }

  std::vector<int64_t> parse_shape() {
    expect('(', "'shape'");
    std::vector<int64_t> shape;
    bool trailing_comma = false;
    while (true) {
      skip_space();
      if (consume(')')) break;
      if (shape.size() >= kMaxDims) fail("the shape has more than 64 dimensions");
      shape.push_back(parse_dim());
      skip_space();
      trailing_comma = consume(',');
      if (!trailing_comma && peek() != ')') fail("expected ',' or ')' in 'shape'");
    }
    if (shape.size() == 1 && !trailing_comma) fail("'shape' (n) is not a tuple; write (n,)");
    return shape;
  }

  std::string_view text_;
  const std::string& path_;
  size_t pos_ = 0;
};

uint32_t read_le(const std::string& bytes, size_t at, size_t width) {
  uint32_t value = 0;
  for (size_t i = 0; i < width; ++i) {
    value |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

// Checks magic and version; returns the header text and sets data_offset past it.
std::string_view header_text(const std::string& bytes, const std::string& path,
                             size_t& data_offset) {
  if (bytes.empty()) throw FormatError(path + ": empty file, not a .npy file");
  if (bytes.size() < 10 || std::string_view(bytes).substr(0, 6) != kMagic) {
    throw FormatError(path + ": not a .npy file (bad magic)");
  }
  const int major = static_cast<unsigned char>(bytes[6]);
  const int minor = static_cast<unsigned char>(bytes[7]);
  if (major < 1 || major > 3 || minor != 0) {
    throw FormatError(path + ": unsupported .npy format version " + std::to_string(major) + "." +
                      std::to_string(minor) + " (1.0, 2.0 and 3.0 are supported)");
  }
  const size_t length_width = major == 1 ? 2 : 4;
  const size_t prefix = 8 + length_width;
  if (bytes.size() < prefix) throw FormatError(path + ": truncated .npy header");
  const size_t header_length = read_le(bytes, 8, length_width);
  if (header_length > kMaxHeaderLength) {
    throw FormatError(path + ": .npy header length " + std::to_string(header_length) +
                      " is implausibly large");
  }
  if (header_length > bytes.size() - prefix) {
    throw FormatError(path + ": truncated .npy header: it should be " +
                      std::to_string(header_length) + " bytes, the file has " +
                      std::to_string(bytes.size() - prefix));
  }
  data_offset = prefix + header_length;
  return std::string_view(bytes).substr(prefix, header_length);
}

// The number of data bytes the shape needs; FormatError if it overflows.
size_t data_bytes(const NpyHeader& header, const std::string& path) {
  size_t count = 1;
  for (const int64_t dim : header.shape) {
    if (dim == 0) return 0;
  }
  for (const int64_t dim : header.shape) {
    if (count > SIZE_MAX / header.item_size / static_cast<size_t>(dim)) {
      throw FormatError(path + ": the shape " + shape_text(header.shape) + " is too large");
    }
    count *= static_cast<size_t>(dim);
  }
  return count * header.item_size;
}

at::Tensor to_tensor(const NpyHeader& header, const char* data) {
  at::Tensor out = at::empty(header.shape, at::kFloat);
  const int64_t count = out.numel();
  float* dst = out.data_ptr<float>();
  if (count == 0) return out;
  if (header.item_size == 4) {
    std::memcpy(dst, data, static_cast<size_t>(count) * 4);
  } else {
    for (int64_t i = 0; i < count; ++i) {
      double value;
      std::memcpy(&value, data + 8 * i, 8);
      dst[i] = static_cast<float>(value);
    }
  }
  return out;
}

std::string header_for(const at::Tensor& array) {
  std::vector<int64_t> shape(array.sizes().begin(), array.sizes().end());
  std::string dict =
      "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape_text(shape) + ", }";
  const size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  const size_t length = dict.size();
  if (length > 0xffff) throw InvalidArgument("write_npy: too many dimensions for a .npy header");
  std::string out(kMagic);
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(length & 0xff);
  out += static_cast<char>((length >> 8) & 0xff);
  return out + dict;
}

}  // namespace

at::Tensor read_npy(const std::string& path) {
  const std::string bytes = read_file(path, file_limits::npy);
  size_t data_offset = 0;
  const std::string_view text = header_text(bytes, path, data_offset);
  const NpyHeader header = HeaderParser(text, path).parse();
  const size_t expected = data_bytes(header, path);
  const size_t found = bytes.size() - data_offset;
  if (found < expected) {
    throw FormatError(path + ": truncated .npy data: shape " + shape_text(header.shape) +
                      " needs " + std::to_string(expected) + " bytes, the file has " +
                      std::to_string(found));
  }
  if (found > expected) {
    throw FormatError(path + ": .npy file has " + std::to_string(found) +
                      " bytes of data, more than the " + std::to_string(expected) + " its shape " +
                      shape_text(header.shape) + " needs");
  }
  return to_tensor(header, bytes.data() + data_offset);
}

at::Tensor read_npy(const std::string& path, const std::vector<int64_t>& shape) {
  at::Tensor array = read_npy(path);
  bool ok = array.dim() == static_cast<int64_t>(shape.size());
  for (size_t i = 0; ok && i < shape.size(); ++i) {
    ok = shape[i] < 0 || array.size(static_cast<int64_t>(i)) == shape[i];
  }
  if (!ok) {
    const std::vector<int64_t> found(array.sizes().begin(), array.sizes().end());
    throw FormatError(path + ": expected an array of shape " + shape_text(shape, true) +
                      ", found shape " + shape_text(found));
  }
  return array;
}

void write_npy(const std::string& path, const at::Tensor& array) {
  if (!array.defined()) throw InvalidArgument("write_npy: the array is undefined");
  if (at::isComplexType(array.scalar_type())) {
    throw InvalidArgument("write_npy: complex arrays are not supported");
  }
  const at::Tensor data = array.detach().to(at::kCPU, at::kFloat).contiguous();
  std::string bytes = header_for(data);
  if (data.numel() > 0) {
    bytes.append(reinterpret_cast<const char*>(data.data_ptr<float>()),
                 static_cast<size_t>(data.numel()) * sizeof(float));
  }
  write_file_atomic(path, bytes);
}

}  // namespace hitmm
