// Line- and tab-separated text (split lists, kinds.tsv, contacts.tsv).
#pragma once
#include <string>
#include <vector>

namespace hitmm {

// The non-empty lines of `text`, each without a trailing '\r'.
std::vector<std::string> nonempty_lines(const std::string& text);
// The tab-separated cells of one line ("a\tb" -> {"a", "b"}).
std::vector<std::string> split_tabs(const std::string& line);

}  // namespace hitmm
