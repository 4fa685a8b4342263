// hitmm: text -> two-person interaction, and the tools around it.
#include <exception>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/runtime.h"

namespace hitmm::cli {

void run_guarded(const std::string& command, const std::function<void()>& body) {
  try {
    body();
  } catch (const hitmm::Error& e) {
    std::cerr << "hitmm " << command << ": " << e.what() << "\n";
    throw CLI::RuntimeError(2);
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "hitmm " << command << ": cannot use '" << e.path1().string() << "': " << e.code().message() << "\n";
    throw CLI::RuntimeError(2);
  } catch (const std::exception& e) {
    std::cerr << "hitmm " << command << ": internal error: " << e.what() << "\n";
    throw CLI::RuntimeError(1);
  }
}

}  // namespace hitmm::cli

int main(int argc, char** argv) {
  CLI::App app{"hitmm: two-person interactions from text (HiTMM), on a CPU"};
  app.set_version_flag("--version", "hitmm 0.1.0");
  int threads = 0;
  app.add_option("--threads", threads,
                 "pins the threads (default: HITMM_NUM_THREADS, else one per model call and the cores for training)")
      ->check(CLI::Range(1, hitmm::max_threads));
  app.require_subcommand(1);
  app.parse_complete_callback([&threads] {
    hitmm::cli::run_guarded("", [&threads] {
      hitmm::init_runtime();
      if (threads > 0) hitmm::set_num_threads(threads);
    });
  });
  hitmm::cli::add_generate_command(app);
  hitmm::cli::add_edit_command(app);
  hitmm::cli::add_info_command(app);
  hitmm::cli::add_convert_command(app);
  hitmm::cli::add_synth_command(app);
  hitmm::cli::add_data_command(app);
  hitmm::cli::add_train_command(app);
  hitmm::cli::add_bench_command(app);
  hitmm::cli::add_eval_command(app);
  hitmm::cli::add_export_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0, a failed command its own status; a value CLI11 itself refuses
    // (a malformed number, one outside an option's range, an unknown option) is bad input: 2.
    const int status = app.exit(e);
    const bool bad_input = status != 0 && dynamic_cast<const CLI::RuntimeError*>(&e) == nullptr;
    return bad_input ? 2 : status;
  }
  return 0;
}
