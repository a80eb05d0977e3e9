#include "vfbeam/io/posture_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam {

nlohmann::json posture_summary_json(const PostureOptions& in, const PostureResult& out,
                                    const std::vector<std::string>& extra_warnings) {
  nlohmann::json j = in;
  j.update(nlohmann::json(static_cast<const PostureStaticResult&>(out)));
  if (in.method != PostureMethod::static_solve) j["t_final"] = out.t_final_s;
  j["warnings"] = joined(out.warnings, extra_warnings);
  return j;
}

std::string posture_outputs_csv_header() {
  std::string h;
  for (const char* k : posture_output_keys()) {
    if (!h.empty()) h += ',';
    h += k;
  }
  return h;
}

std::string posture_outputs_csv_row(const PostureOutputs& o) {
  std::string row;
  for (double v : posture_output_values(o)) {
    if (!row.empty()) row += ',';
    row += format_double(v);
  }
  return row;
}

}  // namespace vfbeam
