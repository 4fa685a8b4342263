#include <ATen/ATen.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/npy.h"

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() /
           ("hitmm_corrupt_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// Seeded random damage to a file's bytes. `hot_size` is the leading part (the BVH hierarchy or
// the .npy header) that half of the position-based mutations aim at.
class Mutator {
 public:
  Mutator(unsigned seed, size_t hot_size, std::vector<std::string> snippets)
      : rng_(seed), hot_size_(hot_size), snippets_(std::move(snippets)) {}

  // Applies one to three mutations and returns their names, for failure messages.
  std::string mutate(std::string& bytes) {
    std::string applied;
    const size_t count = 1 + below(3);
    for (size_t i = 0; i < count; ++i) applied += apply(bytes, below(7)) + " ";
    return applied;
  }

 private:
  size_t below(size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_);
  }
  size_t position(const std::string& bytes) {
    const size_t limit = below(2) == 0 ? std::min(hot_size_, bytes.size()) : bytes.size();
    return below(limit + 1);
  }
  std::string random_bytes(size_t n) {
    std::string out(n, '\0');
    for (char& c : out) c = static_cast<char>(below(256));
    return out;
  }

  std::string apply(std::string& bytes, size_t kind) {
    switch (kind) {
      case 0: {
        const size_t flips = 1 + below(8);
        for (size_t i = 0; i < flips && !bytes.empty(); ++i) {
          const size_t at = std::min(position(bytes), bytes.size() - 1);
          bytes[at] = below(2) ? static_cast<char>(below(256))
                               : static_cast<char>(bytes[at] ^ (1 << below(8)));
        }
        return "flip";
      }
      case 1: {
        const size_t at = position(bytes);
        bytes.erase(at, 1 + below(below(2) ? 16 : 4096));
        return "delete";
      }
      case 2:
        bytes.resize(below(bytes.size() + 1));
        return "truncate";
      case 3:
        if (!bytes.empty()) {
          bytes[bytes.size() / 2 + below(bytes.size() / 2)] ^= static_cast<char>(1 + below(255));
        }
        return "tail-flip";
      case 4: {
        const size_t at = bytes.find_first_of("0123456789", position(bytes));
        if (at != std::string::npos) bytes[at] = static_cast<char>('0' + below(10));
        return "digit";
      }
      case 5: {
        const size_t from = position(bytes);
        const std::string range = bytes.substr(from, 1 + below(2048));
        bytes.insert(position(bytes), range);
        return "duplicate";
      }
      default: {
        const std::string line =
            below(3) == 0 ? random_bytes(1 + below(80)) : snippets_[below(snippets_.size())];
        size_t at = position(bytes);
        const size_t line_start = bytes.rfind('\n', at == 0 ? 0 : at - 1);
        at = below(2) || line_start == std::string::npos ? at : line_start + 1;
        bytes.insert(at, line + "\n");
        return "garbage";
      }
    }
  }

  std::mt19937 rng_;
  size_t hot_size_;
  std::vector<std::string> snippets_;
};

// Runs `call`; success and hitmm::Error naming `path` pass, anything else fails the test.
template <class F>
bool succeeds_or_typed_error(F&& call, const std::string& path, const std::string& what,
                             int& rejected) {
  try {
    call();
    return true;
  } catch (const hitmm::Error& e) {
    ++rejected;
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << what << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": untyped exception: " << e.what();
  } catch (...) {
    ADD_FAILURE() << what << ": non-standard exception";
  }
  return false;
}

const std::vector<std::string> kBvhSnippets = {"nan",
                                               "inf",
                                               "-inf",
                                               "1e999",
                                               "1e-400",
                                               "}",
                                               "{",
                                               "JOINT Extra",
                                               "End Site",
                                               "ROOT Again",
                                               "CHANNELS 7 Xposition",
                                               "CHANNELS 3 Xposition Yposition",
                                               "CHANNELS 6 Xposition Yposition",
                                               "OFFSET 1 2",
                                               "OFFSET nan 0 0",
                                               "Frames: 99999999999",
                                               "Frames: -1",
                                               "Frames: 5000000",
                                               "Frame Time: 0",
                                               "Frame Time: -1",
                                               "MOTION",
                                               "HIERARCHY",
                                               "0x1p3 0 0",
                                               ".",
                                               "-",
                                               "+",
                                               "++1",
                                               std::string("\0\0\0", 3),
                                               std::string(5000, '9'),
                                               "\r\r\r",
                                               "\t \t",
                                               "Frames:",
                                               "Time:"};

const std::vector<std::string> kNpySnippets = {"'descr': '<f8', ",
                                               "'shape': (1,), ",
                                               "(",
                                               ")",
                                               ",",
                                               "True",
                                               "False",
                                               "'",
                                               "\"",
                                               "{",
                                               "}",
                                               "'fortran_order': True, ",
                                               "(99999999999, 99999999999)",
                                               std::string("\0\0\0\0", 4),
                                               "\x93NUMPY\x02\x00",
                                               std::string(70000, ' ')};

TEST(CorruptInputs, DamagedBvhFilesNeverCrash) {
  TempDir dir;
  const std::string original =
      hitmm::read_file(std::string(HITMM_TEST_DATA_DIR) + "/cmu/20_07.bvh", hitmm::file_limits::checkpoint);
  Mutator mutator(20240607u, original.find("MOTION") + 64, kBvhSnippets);
  const std::string path = (dir.path / "damaged.bvh").string();
  int parsed = 0, rejected = 0;
  const int runs = 400;
  for (int run = 0; run < runs; ++run) {
    std::string bytes = original;
    const std::string what = "run " + std::to_string(run) + " (" + mutator.mutate(bytes) + ")";
    hitmm::write_file_atomic(path, bytes);
    hitmm::BvhData data;
    const auto read = [&] { data = hitmm::read_bvh(path); };
    if (!succeeds_or_typed_error(read, path, what, rejected)) continue;
    ++parsed;
    try {
      const at::Tensor positions = data.global_positions();
      EXPECT_EQ(positions.size(0), data.n_frames) << what;
      EXPECT_EQ(positions.size(1), static_cast<int64_t>(data.joints.size())) << what;
    } catch (const hitmm::Error& e) {
      ADD_FAILURE() << what << ": global_positions refused parsed data: " << e.what();
    }
  }
  RecordProperty("parsed", parsed);
  EXPECT_EQ(parsed + rejected, runs);
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, runs / 4);
}

TEST(CorruptInputs, DamagedNpyFilesNeverCrash) {
  TempDir dir;
  const std::string valid = (dir.path / "valid.npy").string();
  hitmm::write_npy(valid, at::arange(60, at::kFloat).reshape({3, 4, 5}));
  const std::string original = hitmm::read_file(valid, hitmm::file_limits::checkpoint);
  Mutator mutator(424242u, 128, kNpySnippets);
  const std::string path = (dir.path / "damaged.npy").string();
  int loaded = 0, rejected = 0;
  const int runs = 400;
  for (int run = 0; run < runs; ++run) {
    std::string bytes = original;
    const std::string what = "run " + std::to_string(run) + " (" + mutator.mutate(bytes) + ")";
    hitmm::write_file_atomic(path, bytes);
    at::Tensor array;
    const auto read = [&] { array = hitmm::read_npy(path); };
    if (!succeeds_or_typed_error(read, path, what, rejected)) continue;
    ++loaded;
    EXPECT_EQ(array.scalar_type(), at::kFloat) << what;
    EXPECT_LE(array.numel() * 4, static_cast<int64_t>(bytes.size())) << what;
  }
  RecordProperty("loaded", loaded);
  EXPECT_EQ(loaded + rejected, runs);
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, runs / 4);
}

}  // namespace
