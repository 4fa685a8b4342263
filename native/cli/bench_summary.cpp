// bench/results/summary.md: one Markdown page of every benchmark result found in the results
// folder (generate.json, train_tokenizer.json, train_tmt.json, distributed.json, blender_retarget.json,
// wordnet.json, eval.md), rewritten after each `hitmm bench` run and by `hitmm bench summary`.
#include "bench_summary.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hitmm/core/atomic_file.h"

namespace hitmm::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

bool read_json(const fs::path& path, Json& out) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    out = Json::parse(in);
  } catch (const Json::exception&) {
    return false;
  }
  return true;
}

std::string num(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string machine_line(const Json& doc) {
  if (!doc.contains("machine")) return "";
  const auto& m = doc["machine"];
  std::string line = "Machine: " + m.value("cpu", std::string("?")) + ", " + std::to_string(m.value("cores", 0)) +
                     " cores";
  if (m.contains("threads")) line += ", " + std::to_string(m["threads"].get<int>()) + " threads";
  if (m.contains("libtorch")) line += ", libtorch " + m["libtorch"].get<std::string>();
  return line + ".\n\n";
}

void generate_section(const Json& doc, std::ostringstream& md) {
  md << "## Generation (`hitmm bench generate`)\n\n" << machine_line(doc);
  md << "| Model | Frames | AITS (s) | text | TMT | TRT | decode | joints | Cold start (s) | Peak RSS (MB) | "
        "TMT GFLOP/s (est.) | matmul GFLOP/s | Interactions/s at 1 / 4 / 16 variations |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : doc["results"]) {
    const auto& s = r["stage_seconds"];
    const auto& ips = r["interactions_per_second_by_variations"];
    auto rate = [&](const char* k) { return ips.contains(k) ? num(ips[k].get<double>(), 1) : std::string("-"); };
    md << "| " << r.value("model", std::string("?")) << " | " << r.value("frames", 0) << " | "
       << num(r["aits_seconds"].get<double>()) << " | " << num(s.value("text", 0.0)) << " | "
       << num(s.value("tmt", 0.0)) << " | " << num(s.value("trt", 0.0)) << " | " << num(s.value("decode", 0.0))
       << " | " << (s.contains("joints") ? num(s["joints"].get<double>()) : std::string("-")) << " | "
       << num(r["cold_start_seconds"].get<double>(), 2) << " | " << num(r["peak_rss_mb"].get<double>(), 0)
       << " | " << num(r["tmt_gflops_estimated"].get<double>(), 1) << " | "
       << num(r["matmul_gflops"].get<double>(), 1) << " | " << rate("1") << " / " << rate("4") << " / "
       << rate("16") << " |\n";
  }
  md << "\n";
}

void training_section(const Json& doc, const std::string& title, const std::string& unit, std::ostringstream& md) {
  md << "## " << title << "\n\n" << machine_line(doc);
  md << "| Config | Batch | Length | Steps | " << unit << " |\n|---|---|---|---|---|\n";
  for (const auto& r : doc["results"]) {
    const double rate = r.contains("windows_per_second") ? r["windows_per_second"].get<double>()
                                                          : r.value("sequences_per_second", 0.0);
    md << "| " << r.value("config", std::string("?")) << " | " << r.value("batch", 0) << " | "
       << r.value("window", 0) << " | " << r.value("steps", 0) << " | " << num(rate, 1) << " |\n";
  }
  md << "\n";
}

void distributed_section(const Json& doc, std::ostringstream& md) {
  md << "## Data-parallel training (`bash scripts/bench_distributed.sh`)\n\n" << doc.value("note", std::string())
     << "; " << doc.value("steps", 0) << " steps.\n\n| Stage | 1 process | 2 processes | Scaling |\n|---|---|---|---|\n";
  for (const auto& [key, label] : {std::pair<const char*, const char*>{"tokenizer_windows_per_second", "tokenizer (windows/s)"},
                                   {"tmt_sequences_per_second", "TMT (sequences/s)"}}) {
    if (!doc.contains(key)) continue;
    const double one = doc[key].value("1", 0.0), two = doc[key].value("2", 0.0);
    md << "| " << label << " | " << num(one, 1) << " | " << num(two, 1) << " | " << num(one > 0 ? two / one : 0.0, 2)
       << "x |\n";
  }
  md << "\n";
}

void retarget_section(const Json& doc, std::ostringstream& md) {
  md << "## Blender retargeting (`bench/blender_retarget.py`)\n\n" << doc.value("what", std::string()) << "; median of "
     << doc.value("repeats", 0) << " repeats.\n\n| Method | Seconds | Keys |\n|---|---|---|\n";
  for (const auto& [name, r] : doc["median_of_repeats"].items()) {
    md << "| " << name << " | " << num(r.value("total_s", 0.0)) << " | " << num(r.value("keys", 0.0), 0) << " |\n";
  }
  md << "\n";
}

void wordnet_section(const Json& doc, std::ostringstream& md) {
  md << "## WordNet front end (`hitmm bench wordnet`)\n\n" << machine_line(doc) << "Database "
     << doc.value("wordnet_dir", std::string("?")) << ": load " << num(doc.value("load_ms", 0.0), 1)
     << " ms, the vocabulary lemmatised in " << num(doc.value("vocabulary_index_ms", 0.0), 1) << " ms; "
     << num(doc.value("mean_ms_per_prompt", 0.0)) << " ms per prompt (mean), "
     << num(doc.value("worst_ms_per_prompt", 0.0)) << " ms (worst).\n\n| Prompt | Read as | ms |\n|---|---|---|\n";
  for (const auto& p : doc["prompts"]) {
    md << "| " << p.value("text", std::string()) << " | " << p.value("reading", std::string()) << " | "
       << num(p.value("ms", 0.0)) << " |\n";
  }
  md << "\n";
}

}  // namespace

std::string write_bench_summary(const std::string& results_dir) {
  const fs::path dir(results_dir);
  std::ostringstream md;
  md << "# hitmm benchmark results\n\nWritten by `hitmm bench` from the JSON files beside this page; each "
        "section names the command that produced it.\n\n";
  Json doc;
  if (read_json(dir / "generate.json", doc)) generate_section(doc, md);
  if (read_json(dir / "train_tokenizer.json", doc))
    training_section(doc, "Tokenizer training (`hitmm bench train-tokenizer`)", "Windows/s", md);
  if (read_json(dir / "train_tmt.json", doc))
    training_section(doc, "TMT training (`hitmm bench train-tmt`)", "Sequences/s", md);
  if (read_json(dir / "distributed.json", doc)) distributed_section(doc, md);
  if (read_json(dir / "blender_retarget.json", doc)) retarget_section(doc, md);
  if (read_json(dir / "wordnet.json", doc)) wordnet_section(doc, md);
  if (fs::exists(dir / "eval.md")) md << "## Quality (`hitmm eval`)\n\nSee [eval.md](eval.md).\n";
  const auto path = (dir / "summary.md").string();
  fs::create_directories(dir);
  write_file_atomic(path, md.str());
  return path;
}

}  // namespace hitmm::cli
