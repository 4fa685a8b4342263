#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/text/torchscript_text_encoder.h"
#include "hitmm/text/vocabulary.h"
#include "text_test_support.h"

namespace hitmm {
namespace {

const std::vector<std::string> kCaptions = {"one person waves", "the other person waves back",
                                            "two people hug"};

// A scripted "text tower": masked mean of an embedding table over non-pad ids -> [B, D].
torch::jit::Module mean_embedding_module(const torch::Tensor& table) {
  torch::jit::Module m("MeanEmbedding");
  m.register_parameter("table", table, /*is_buffer=*/false);
  m.define(R"(
def forward(self, ids):
    keep = (ids != 0).float().unsqueeze(-1)
    embedded = torch.embedding(self.table, ids)
    return (embedded * keep).sum(1) / keep.sum(1)
)");
  return m;
}

torch::jit::Module module_with_forward(const std::string& body) {
  torch::jit::Module m("Bad");
  m.define("def forward(self, ids):\n    " + body + "\n");
  return m;
}

struct Fixture {
  test::ScratchDir dir;
  Vocabulary vocabulary = Vocabulary::build(kCaptions);
  std::string module_path = dir.file("clip.pt");
  torch::Tensor table;

  Fixture() {
    torch::manual_seed(3);
    table = torch::randn({vocabulary.size() + 5, 8});
    mean_embedding_module(table).save(module_path);
    vocabulary.save(dir.file("clip.vocab.json"));
  }
  // The expected sentence vector of one caption: the mean of its ids' rows.
  torch::Tensor expected(const std::string& text) const {
    auto ids = vocabulary.encode(text, 77).ids;
    return table.index_select(0, torch::tensor(ids)).mean(0);  // [8]
  }
};

TEST(TorchScriptEncoder, DefaultVocabularyPathSitsNextToTheModule) {
  EXPECT_EQ(default_vocabulary_path("/m/clip.pt"), "/m/clip.vocab.json");
  EXPECT_EQ(default_vocabulary_path("/m.d/clip"), "/m.d/clip.vocab.json");
  EXPECT_EQ(default_vocabulary_path("clip.v2.pt"), "clip.v2.vocab.json");
  EXPECT_EQ(default_vocabulary_path("/m/.hidden"), "/m/.hidden.vocab.json");
}

TEST(TorchScriptEncoder, LoadsAScriptedModuleAndEncodes) {
  Fixture f;
  TorchScriptEncoderOptions options;
  options.module_path = f.module_path;
  auto encoder = TorchScriptTextEncoder::load(options);
  EXPECT_EQ(encoder->kind(), "torchscript");
  EXPECT_EQ(encoder->dim(), 8);
  EXPECT_EQ(encoder->vocabulary(), f.vocabulary);
  auto batch = encoder->tokenize({"one person waves", "two people hug tightly"});
  EXPECT_EQ(batch.ids.size(1), 77);  // fixed context length
  EXPECT_EQ(batch.n_unknown[1], 1);
  auto out = encoder->encode_tokens(batch);
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{2, 8}));
  EXPECT_TRUE(torch::allclose(out[0], f.expected("one person waves"), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out[1], f.expected("two people hug tightly"), 1e-5, 1e-6));

  options.pad_to_max_tokens = false;
  auto variable = TorchScriptTextEncoder::load(options, f.vocabulary);
  auto ids = variable->tokenize({"one person waves"}).ids;
  EXPECT_EQ(ids.size(1), 4);
  EXPECT_TRUE(torch::allclose(variable->encode({"one person waves"})[0],
                              f.expected("one person waves"), 1e-5, 1e-6));
}

TEST(TorchScriptEncoder, RefusesAFileThatIsNotAnArchive) {
  Fixture f;
  test::write_bytes(f.dir.file("fake.pt"), "this is not a zip archive");
  TorchScriptEncoderOptions options;
  options.module_path = f.dir.file("fake.pt");
  options.vocabulary_path = f.dir.file("clip.vocab.json");
  auto message = test::message_of<FormatError>([&] { TorchScriptTextEncoder::load(options); });
  EXPECT_NE(message.find("fake.pt"), std::string::npos) << message;
  EXPECT_NE(message.find("not a TorchScript archive"), std::string::npos) << message;
}

TEST(TorchScriptEncoder, MissingFilesAreIoErrorsNamingThem) {
  Fixture f;
  TorchScriptEncoderOptions options;
  options.module_path = f.dir.file("absent.pt");
  auto module = test::message_of<IoError>([&] { TorchScriptTextEncoder::load(options); });
  EXPECT_NE(module.find("absent.pt"), std::string::npos) << module;
  mean_embedding_module(f.table).save(f.dir.file("novocab.pt"));
  options.module_path = f.dir.file("novocab.pt");
  auto vocab = test::message_of<IoError>([&] { TorchScriptTextEncoder::load(options); });
  EXPECT_NE(vocab.find("novocab.vocab.json"), std::string::npos) << vocab;
  test::write_bytes(f.dir.file("novocab.vocab.json"), "{}");
  auto bad_vocab = test::message_of<FormatError>([&] { TorchScriptTextEncoder::load(options); });
  EXPECT_NE(bad_vocab.find("novocab.vocab.json"), std::string::npos) << bad_vocab;
}

TEST(TorchScriptEncoder, RefusesWrongOutputShapes) {
  Fixture f;
  const std::vector<std::string> bodies = {
      "return torch.zeros([ids.size(0), 3, 4])",  // 3-D
      "return torch.zeros([1, 4])",               // ignores the batch
      "return ids",                               // int64, not floating
      "return (ids, ids)",                        // not a tensor
      "return torch.zeros([ids.size(0), 0])",     // D = 0
  };
  int i = 0;
  for (const auto& body : bodies) {
    const std::string path = f.dir.file("bad" + std::to_string(i++) + ".pt");
    module_with_forward(body).save(path);
    TorchScriptEncoderOptions options;
    options.module_path = path;
    options.vocabulary_path = f.dir.file("clip.vocab.json");
    auto message = test::message_of<FormatError>([&] { TorchScriptTextEncoder::load(options); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

TEST(TorchScriptEncoder, ForwardFailureAtEncodeNamesTheFile) {
  Fixture f;
  // A table too small for the vocabulary: the probe ([CLS], [UNK]) passes, real words do not.
  mean_embedding_module(torch::randn({3, 8})).save(f.dir.file("small.pt"));
  TorchScriptEncoderOptions options;
  options.module_path = f.dir.file("small.pt");
  auto encoder = TorchScriptTextEncoder::load(options, f.vocabulary);
  auto message = test::message_of<FormatError>([&] { encoder->encode({"one person waves"}); });
  EXPECT_NE(message.find("small.pt"), std::string::npos) << message;
}

}  // namespace
}  // namespace hitmm
