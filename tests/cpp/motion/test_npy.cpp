#include <ATen/ATen.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <numeric>
#include <random>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/npy.h"
#include "../test_errors.h"

namespace {

using hitmm::test::expect_error;

namespace fs = std::filesystem;

// A fresh directory for one test, removed with everything in it at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() / ("hitmm_npy_" + std::string(info->test_suite_name()) + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
};


// A .npy file built by hand: the given version, header dict and raw data bytes.
std::string npy_bytes(int major, const std::string& dict, const std::string& data) {
  std::string header = dict;
  const size_t prefix = major == 1 ? 10 : 12;
  header.append((64 - (prefix + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const size_t length_bytes = major == 1 ? 2 : 4;
  for (size_t i = 0; i < length_bytes; ++i)
    out += static_cast<char>((header.size() >> (8 * i)) & 0xff);
  return out + header + data;
}

template <class T>
std::string raw(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

std::string dict_for(const std::string& descr, const std::string& shape, bool fortran = false) {
  return "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
         ", 'shape': " + shape + ", }";
}

void expect_npy_error(const TempDir& dir, const std::string& bytes,
                      const std::vector<std::string>& parts) {
  const std::string path = dir.file("bad.npy");
  hitmm::write_file_atomic(path, bytes);
  std::vector<std::string> with_path = parts;
  with_path.push_back(path);
  expect_error<hitmm::FormatError>([&] { hitmm::read_npy(path); }, with_path);
}

// ---------------------------------------------------------------------------------------------

TEST(NpyRoundTrip, ShapesSurviveWriteAndRead) {
  TempDir dir;
  const std::vector<std::vector<int64_t>> shapes = {{}, {5}, {3, 262}, {2, 4, 22, 3}, {0, 3}};
  for (const auto& shape : shapes) {
    const int64_t count =
        std::accumulate(shape.begin(), shape.end(), int64_t{1}, std::multiplies<>());
    const at::Tensor array = at::arange(count, at::kFloat).reshape(shape) * 0.37 - 5.0;
    const std::string path = dir.file("a.npy");
    hitmm::write_npy(path, array);
    const at::Tensor back = hitmm::read_npy(path);
    EXPECT_EQ(back.sizes(), array.sizes());
    EXPECT_EQ(back.scalar_type(), at::kFloat);
    EXPECT_TRUE(at::equal(back, array));
  }
}

TEST(NpyRoundTrip, HeaderIsVersion1AlignedTo64) {
  TempDir dir;
  const std::string path = dir.file("a.npy");
  hitmm::write_npy(path, at::ones({3, 262}, at::kDouble));
  const std::string bytes = hitmm::read_file(path, hitmm::file_limits::checkpoint);
  ASSERT_GT(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t header_length = static_cast<unsigned char>(bytes[8]) |
                               (static_cast<size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  EXPECT_EQ((10 + header_length) % 64, 0u);
  EXPECT_EQ(bytes[10 + header_length - 1], '\n');
  const std::string header = bytes.substr(10, header_length);
  EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos) << header;
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos) << header;
  EXPECT_NE(header.find("'shape': (3, 262)"), std::string::npos) << header;
  EXPECT_EQ(bytes.size(), 10 + header_length + 3 * 262 * 4);
}

TEST(NpyRoundTrip, NonContiguousInputIsWrittenInCOrder) {
  TempDir dir;
  const at::Tensor array = at::arange(12, at::kFloat).reshape({3, 4}).t();
  hitmm::write_npy(dir.file("t.npy"), array);
  EXPECT_TRUE(at::equal(hitmm::read_npy(dir.file("t.npy")), array.contiguous()));
}

TEST(NpyRead, HandBuiltFloat64) {
  TempDir dir;
  const std::vector<double> values = {1.5, -2.25, 3.0, 1e-3, 1e10, -0.0};
  const std::string path = dir.file("f8.npy");
  hitmm::write_file_atomic(path, npy_bytes(1, dict_for("<f8", "(2, 3)"), raw(values)));
  const at::Tensor array = hitmm::read_npy(path);
  ASSERT_EQ(array.sizes(), (at::IntArrayRef{2, 3}));
  EXPECT_EQ(array.scalar_type(), at::kFloat);
  const auto a = array.accessor<float, 2>();
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(a[i / 3][i % 3], static_cast<float>(values[i]));
}

TEST(NpyRead, Version2And3Headers) {
  TempDir dir;
  const std::vector<float> values = {1, 2, 3, 4};
  for (const int major : {2, 3}) {
    const std::string path = dir.file("v" + std::to_string(major) + ".npy");
    hitmm::write_file_atomic(path, npy_bytes(major, dict_for("<f4", "(4,)"), raw(values)));
    const at::Tensor array = hitmm::read_npy(path);
    ASSERT_EQ(array.sizes(), (at::IntArrayRef{4}));
    EXPECT_TRUE(at::equal(array, at::tensor(values)));
  }
}

TEST(NpyRead, HeaderVariants) {
  TempDir dir;
  const std::string path = dir.file("v.npy");
  const std::vector<float> values = {7, 8};
  const std::vector<std::string> dicts = {
      "{\"descr\": \"<f4\", \"fortran_order\": False, \"shape\": (2,)}",
      "{'shape': (1,2), 'fortran_order': False, 'descr': '<f4'}",
      "{'descr':'<f4','fortran_order':False,'shape':( 2 , 1 , ),}"};
  for (const std::string& dict : dicts) {
    hitmm::write_file_atomic(path, npy_bytes(1, dict, raw(values)));
    EXPECT_EQ(hitmm::read_npy(path).numel(), 2) << dict;
  }
  hitmm::write_file_atomic(path, npy_bytes(1, dict_for("<f4", "()"), raw(std::vector<float>{9})));
  const at::Tensor scalar = hitmm::read_npy(path);
  EXPECT_EQ(scalar.dim(), 0);
  EXPECT_EQ(scalar.item<float>(), 9.0f);
}

TEST(NpyRead, ShapeCheckOverload) {
  TempDir dir;
  const std::string path = dir.file("s.npy");
  hitmm::write_npy(path, at::zeros({3, 262}));
  EXPECT_EQ(hitmm::read_npy(path, {-1, 262}).size(0), 3);
  EXPECT_EQ(hitmm::read_npy(path, {3, 262}).size(1), 262);
  expect_error<hitmm::FormatError>(
      [&] {
        hitmm::read_npy(path, {-1, 263});
      },
      {path, "expected an array of shape (any, 263)", "found shape (3, 262)"});
  expect_error<hitmm::FormatError>([&] { hitmm::read_npy(path, {-1}); },
                                   {path, "(any,)", "(3, 262)"});
  expect_error<hitmm::FormatError>(
      [&] {
        hitmm::read_npy(path, {3, 262, 1});
      },
      {path, "(3, 262, 1)"});
}

// ---------------------------------------------------------------------------------------------

TEST(NpyErrors, WrongDtype) {
  TempDir dir;
  const std::string data = raw(std::vector<int32_t>{1, 2});
  expect_npy_error(dir, npy_bytes(1, dict_for("<i4", "(2,)"), data), {"unsupported dtype '<i4'"});
  expect_npy_error(dir, npy_bytes(1, dict_for("|f4", "(2,)"), data), {"unsupported dtype '|f4'"});
  expect_npy_error(dir, npy_bytes(1, dict_for(">f8", "(1,)"), raw(std::vector<double>{1})),
                   {"big-endian dtype '>f8'"});
}

TEST(NpyErrors, FortranOrder) {
  TempDir dir;
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(2,)", true), raw(std::vector<float>{1, 2})),
                   {"Fortran order"});
}

TEST(NpyErrors, TruncatedAndOversizedData) {
  TempDir dir;
  const std::string good =
      npy_bytes(1, dict_for("<f4", "(3, 2)"), raw(std::vector<float>(6, 1.0f)));
  expect_npy_error(dir, good.substr(0, good.size() - 1),
                   {"truncated .npy data", "(3, 2)", "needs 24 bytes", "has 23"});
  expect_npy_error(dir, good + "x", {"25 bytes of data, more than the 24"});
  expect_npy_error(dir, good.substr(0, 30), {"truncated .npy header"});
  expect_npy_error(dir, good.substr(0, 9), {"bad magic"});
}

TEST(NpyErrors, BadHeaders) {
  TempDir dir;
  const std::string data = raw(std::vector<float>{1, 2});
  expect_npy_error(dir, "PK\x03\x04 this is a zip file", {"bad magic"});
  std::string v4 = npy_bytes(1, dict_for("<f4", "(2,)"), data);
  v4[6] = 4;
  expect_npy_error(dir, v4, {"unsupported .npy format version 4.0"});
  std::string huge = npy_bytes(2, dict_for("<f4", "(2,)"), data);
  huge[11] = '\x7f';
  expect_npy_error(dir, huge, {"implausibly large"});
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(2)"), data), {"not a tuple"});
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(-2,)"), data),
                   {"not a non-negative integer"});
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(99999999999999999999,)"), data),
                   {"too large"});
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(4294967296, 4294967296, 4294967296)"), data),
                   {"too large"});
  expect_npy_error(dir, npy_bytes(1, "{'descr': '<f4', 'shape': (2,)}", data), {"needs the keys"});
  expect_npy_error(
      dir,
      npy_bytes(1, "{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (2,)}", data),
      {"'descr' appears twice"});
  expect_npy_error(dir, npy_bytes(1, dict_for("<f4", "(2,)") + " x", data), {"unexpected text"});
  expect_npy_error(dir,
                   npy_bytes(1, "{'descr': '<f4', 'fortran_order': Maybe, 'shape': (2,)}", data),
                   {"True or False"});
  expect_npy_error(
      dir, npy_bytes(1, "{'descr': '<f4', 'fortran_order': False, 'shape': (2,), 'x': 1}", data),
      {"unknown header key 'x'"});
  expect_npy_error(dir, npy_bytes(1, "{'descr: '<f4'}", data), {"bad .npy header"});
}

TEST(NpyErrors, EmptyAndMissingFiles) {
  TempDir dir;
  expect_npy_error(dir, "", {"empty file"});
  const std::string missing = dir.file("missing.npy");
  expect_error<hitmm::IoError>([&] { hitmm::read_npy(missing); }, {missing, "No such file"});
  expect_error<hitmm::IoError>([&] { hitmm::read_npy(missing, {-1}); }, {missing});
}

TEST(NpyErrors, WriteRefusesBadArguments) {
  TempDir dir;
  EXPECT_THROW(hitmm::write_npy(dir.file("u.npy"), at::Tensor()), hitmm::InvalidArgument);
  expect_error<hitmm::IoError>([&] { hitmm::write_npy(dir.file("no/dir/a.npy"), at::zeros({2})); },
                               {dir.file("no/dir/a.npy")});
}

// ---------------------------------------------------------------------------------------------

TEST(AtomicFile, ReplacesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.file("f.txt");
  hitmm::write_file_atomic(path, "a much longer first version of the content\n");
  hitmm::write_file_atomic(path, "second");
  EXPECT_EQ(hitmm::read_file(path, hitmm::file_limits::checkpoint), "second");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"f.txt"});
}

TEST(AtomicFile, MissingDirectoryThrowsAndLeavesNoTempFile) {
  TempDir dir;
  const std::string path = dir.file("missing/f.txt");
  expect_error<hitmm::IoError>([&] { hitmm::write_file_atomic(path, "x"); },
                               {path, "No such file or directory"});
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFile, FailedRenameRemovesTheTempFile) {
  TempDir dir;
  const std::string target = dir.file("occupied");
  fs::create_directories(fs::path(target) / "child");
  expect_error<hitmm::IoError>([&] { hitmm::write_file_atomic(target, "x"); }, {target});
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"occupied"});
}

TEST(AtomicFile, ContentIsCompleteAndBinarySafe) {
  TempDir dir;
  std::mt19937 rng(7);
  std::string bytes(3 * 1024 * 1024 + 17, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  const std::string path = dir.file("big.bin");
  hitmm::write_file_atomic(path, bytes);
  EXPECT_EQ(fs::file_size(path), bytes.size());
  EXPECT_TRUE(hitmm::read_file(path, hitmm::file_limits::checkpoint) == bytes);
  hitmm::write_file_atomic(path, "");
  EXPECT_EQ(hitmm::read_file(path, hitmm::file_limits::checkpoint), "");
}

TEST(AtomicFile, ReadErrorsNameThePath) {
  TempDir dir;
  const std::string missing = dir.file("nothing");
  expect_error<hitmm::IoError>([&] { hitmm::read_file(missing, hitmm::file_limits::checkpoint); }, {missing, "No such file"});
  expect_error<hitmm::IoError>([&] { hitmm::read_file(dir.path.string(), hitmm::file_limits::checkpoint); },
                               {dir.path.string(), "Is a directory"});
}

}  // namespace
