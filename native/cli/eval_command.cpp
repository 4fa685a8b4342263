// hitmm eval: the Table-II evaluation of a model (with the ground truth graded the same way), its
// physical metrics and the editing table; prints the Markdown and writes JSON + Markdown.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "hitmm/eval/evaluation.h"
#include "hitmm/core/atomic_file.h"

namespace hitmm::cli {

void add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvaluationOptions>();
  auto out = std::make_shared<std::string>("bench/results/eval");
  auto* cmd = app.add_subcommand("eval", "grade a model with the evaluator: R-precision, FID, MM Dist, Diversity, "
                                         "MModality, physical metrics, editing");
  cmd->add_option("--model", o->model_dir, "the model folder (default: the bundled model)");
  cmd->add_option("--evaluator", o->evaluator, "the evaluator file (default: <model>/evaluator.ckpt)");
  cmd->add_option("--data", o->data, "InterHuman-format folder(s) whose split is graded")->required();
  cmd->add_option("--split", o->split, "train, val, test, test_phrasing (the test clips with held-out captions) or all")->capture_default_str();
  cmd->add_option("--batch", o->batch_size, "R-precision batch size (32 for small test sets, 96 as on InterHuman)")
      ->capture_default_str();
  cmd->add_option("--repetitions", o->repetitions, "repetitions each figure is the mean of")->capture_default_str();
  cmd->add_option("--max-clips", o->max_clips, "grade at most this many clips (-1: all)")->capture_default_str();
  cmd->add_option("--mm-texts", o->mm_texts, "captions for MModality (0: skip)")->capture_default_str();
  cmd->add_option("--mm-generations", o->mm_generations, "generations per MModality caption")->capture_default_str();
  cmd->add_option("--edit-clips", o->edit_clips, "clips for the editing table (0: skip)")->capture_default_str();
  cmd->add_option("--edit-repetitions", o->edit_repetitions, "repetitions of the editing table")->capture_default_str();
  cmd->add_flag("--no-refine{false}", o->refine, "generate and edit without the contact refinement");
  cmd->add_flag("--no-wordnet{false}", o->wordnet, "read the captions word for word (no WordNet for unknown words)");
  cmd->add_option("--sequence-clips", o->sequence_clips,
                  "clips for the sequences table: two-prompt sequences graded per segment (0: skip)")
      ->capture_default_str();
  cmd->add_option("--edit-accuracy-clips", o->edit_accuracy_clips,
                  "clips for the edit-accuracy table: new texts, one-person edits, reactions (0: skip)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the generations and the random batches")->capture_default_str();
  add_sampling_options(*cmd, o->sampling);
  cmd->add_option("--out", *out, "writes OUT.json and OUT.md")->capture_default_str();
  cmd->callback([o, out] {
    run_guarded("eval", [&] {
      const auto report = evaluate(*o, [](const std::string& line) { std::cerr << "hitmm eval: " << line << "\n"; });
      const std::filesystem::path base(*out);
      if (base.has_parent_path()) std::filesystem::create_directories(base.parent_path());
      const auto md = report.to_markdown();
      write_file_atomic(base.string() + ".json", report.to_json());
      write_file_atomic(base.string() + ".md", md);
      std::cout << md << "\nwrote " << base.string() << ".json and " << base.string() << ".md\n";
    });
  });
}

}  // namespace hitmm::cli
