// The paper's published numbers (Bernabe, Evans et al.; cited in full in docs/physics.md) and
// a study's results beside them: its Table 1 (dry compaction of the 240-sphere pack), its
// times to 14 % strain at 873 K, 80 MPa, R = 40 um (compared as ratios: the paper's time unit
// does not follow from the SI constants), and its Table 2 (compared with table2_paper, the
// paper's convention). Every entry: paper value, its uncertainty or standard deviation as
// published, ours with our uncertainty, and the difference.
#pragma once

#include "study_analysis.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pscreep::analysis
{
  /// analysis.json's `paper_comparison`; `preparation_directories` are the study's pack
  /// preparation runs (their summary.json `dry_compaction` gives Table 1).
  nlohmann::json paper_comparison(const StudyAnalysis &analysis,
                                  const std::vector<std::string> &preparation_directories);

  /// The comparison as Markdown tables (table2.md, the main job's printed summary).
  std::string paper_comparison_markdown(const nlohmann::json &comparison);
}  // namespace pscreep::analysis
