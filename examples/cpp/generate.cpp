// The smallest program on hitmm's public headers: a sentence -> a two-person interaction file.
//   hitmm_example "two people shake hands" shake.json [MODEL_DIR] [SECONDS]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction_io.h"
#include "hitmm/sample/pipeline.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TEXT OUT.json [MODEL_DIR] [SECONDS]\n", argv[0]);
    return 2;
  }
  try {
    const hitmm::Pipeline pipeline = hitmm::Pipeline::load(argc > 3 ? argv[3] : "");
    hitmm::GenerateOptions options;
    options.text = argv[1];
    options.seconds = argc > 4 ? std::atof(argv[4]) : 0.0;  // 0: the model estimates the length
    options.seed = 1;
    const hitmm::GenerateResult result = pipeline.generate(options);
    for (const std::string& warning : result.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    const hitmm::Interaction& interaction = result.interactions.front();
    hitmm::save_interaction_json(interaction, argv[2]);
    std::printf("%s: %lld frames at %.0f fps\n", argv[2], static_cast<long long>(interaction.n_frames()),
                interaction.fps);
    return 0;
  } catch (const hitmm::InvalidArgument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const hitmm::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
