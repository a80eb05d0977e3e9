#pragma once
/// \file activation_path.hpp
/// Parsers of activation inputs: the sweep's command-line lists — activation vectors
/// "lca=0.6,ia=0.6,ta=0.1" (keys lca, ia, pca, ct, ta; omitted keys are 0; each key at most
/// once; values in [0, 1]) and λ lists "0,0.2,0.5" (values in [0, 1]) — and the batch's
/// activation grids and CSV tables.
#include <cstddef>
#include <string>
#include <vector>

#include "vfbeam/core/posture_equations.hpp"

namespace vfbeam::cli {

/// Deprecated: the key of muscle k in model order; use to_string(Muscle) (core/muscle.hpp).
[[deprecated("use to_string(Muscle)")]] const char* muscle_key(int k);
/// Deprecated: the index of an exact lower-case key, or −1; use muscle_named (core/muscle.hpp),
/// which also takes any letter case and the a_ of the CSV columns.
[[deprecated("use muscle_named")]] int muscle_index(const std::string& key);

/// Throws InvalidInput(option, …) for anything malformed.
Activations parse_activation_list(const std::string& option, const std::string& text);
/// The muscles an activation list that parse_activation_list accepted names.
std::vector<Muscle> named_muscles(const std::string& text);
std::vector<double> parse_lambda_list(const std::string& option, const std::string& text);

/// A full-factorial grid of activation vectors, "lca=0:1:11,ia=0:1:11,ta=0.3": per muscle
/// either start:end:count (count ≥ 1 values from start to end inclusive, evenly spaced; start
/// and end in [0, 1]) or one value; omitted muscles are 0, each muscle at most once. The first
/// muscle named varies slowest (nested loops in the order written). At most `max_rows` rows.
std::vector<Activations> parse_activation_grid(const std::string& option, const std::string& text,
                                               std::size_t max_rows = 1000000);

/// A table of activation vectors in CSV: a header row naming columns among lca, ia, pca, ct,
/// ta (or a_lca, a_ia, a_pca, a_ct, a_ta, as branch.csv writes them), in any letter case, each
/// at most once and in any order, optionally with a unit ("lca [-]", or "lca [%]" for percent);
/// then one row per vector with a number in [0, 1] in every column. Omitted muscles are 0; other
/// columns are ignored, and `warnings` (when given) receives a sentence naming them. The table
/// is read by read_csv_table (csv_table.hpp: ',', ';' or tab between fields, a byte-order mark,
/// CRLF). `source` names the input in messages, which give its line and column ("combos.csv
/// line 7 column ta").
std::vector<Activations> parse_activation_table(const std::string& source, const std::string& csv,
                                                std::vector<std::string>* warnings = nullptr);

}  // namespace vfbeam::cli
