#include "vfbeam/cli/activation_path.hpp"

#include <algorithm>

#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == sep) { parts.push_back(cur); cur.clear(); }
    else cur += c;
  }
  parts.push_back(cur);
  return parts;
}

}  // namespace

Activations parse_activation_list(const std::string& option, const std::string& text) {
  if (text.empty()) throw InvalidInput(option, "empty activation list (expected e.g. lca=0.5,ia=0.5,ta=0.2)");
  Activations a;
  bool seen[5] = {false, false, false, false, false};
  static const char* keys[5] = {"lca", "ia", "pca", "ct", "ta"};
  double* slots[5] = {&a.lca, &a.ia, &a.pca, &a.ct, &a.ta};
  for (const std::string& item : split(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidInput(option, "'" + item + "' is not of the form key=value (keys: lca, ia, pca, ct, ta)");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    int k = -1;
    for (int i = 0; i < 5; ++i)
      if (key == keys[i]) k = i;
    if (k < 0) throw InvalidInput(option, "unknown muscle '" + key + "' (keys: lca, ia, pca, ct, ta)");
    if (seen[k]) throw InvalidInput(option, "muscle '" + key + "' is given twice");
    seen[k] = true;
    *slots[k] = parse_number_in(option + " " + key, value, 0.0, 1.0);
  }
  return a;
}

std::vector<double> parse_lambda_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  for (const std::string& item : split(text, ',')) out.push_back(parse_number_in(option, item, 0.0, 1.0));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace vfbeam::cli
