// The hitmm command's subcommands: each adds itself to the app and runs when it is chosen.
#pragma once
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace hitmm {
struct SamplingOptions;
}

namespace hitmm::cli {

// Runs a subcommand's body: a hitmm::Error, or a std::filesystem error (named by its path), is
// printed as "hitmm <command>: <message>" and exits 2; any other exception exits 1 with an
// "internal error" message. Never lets an exception escape.
void run_guarded(const std::string& command, const std::function<void()>& body);

// --iterations, --cfg-tmt, --cfg-trt, --temperature, --top-k, --choice-noise (generate, edit, eval).
void add_sampling_options(CLI::App& cmd, SamplingOptions& s);

void add_convert_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_data_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_bench_command(CLI::App& app);
// hitmm bench refine (bench_refine.cpp) and modifiers (bench_modifiers.cpp), added by add_bench_command.
void add_bench_refine(CLI::App& bench);
void add_bench_modifiers(CLI::App& bench);
void add_bench_readings(CLI::App& bench);
void add_generate_command(CLI::App& app);
void add_edit_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_info_command(CLI::App& app);

}  // namespace hitmm::cli
