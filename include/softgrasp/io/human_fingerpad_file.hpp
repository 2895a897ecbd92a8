#pragma once
/// @file
/// The human fingerpad data file (format "softgrasp-human-fingerpad-1", docs/fem.md;
/// data/human_fingerpad.json): measured contact areas and force–displacement points of human
/// fingerpads pressed by a plate, each with its source, what it was read from and its series.

#include <map>
#include <string>
#include <vector>

namespace softgrasp::io {

/// One measured value of the human data file, with its provenance.
struct HumanDataPoint {
  double force = 0.0;  ///< N
  double value = 0.0;  ///< contact area (m²) or displacement (m)
  std::string series;  ///< points of one series have increasing forces
  std::string source;  ///< a key of the file's "sources"
  std::string where;   ///< table / figure / page
  std::string finger;
  bool flat_plate = true;
  std::string read;  ///< "table", "text" or "digitised from figure N"
};

/// The human fingerpad data file (format "softgrasp-human-fingerpad-1", docs/fem.md).
struct HumanFingerpadData {
  std::vector<HumanDataPoint> contact_area;        ///< value = area (m²)
  std::vector<HumanDataPoint> force_displacement;  ///< value = displacement (m)
  std::map<std::string, std::string> sources;      ///< key → "authors (year), journal"
  std::vector<std::string> not_found;              ///< what could not be found
};

/// Reads and validates the file: its format tag, units {N, m^2, m}, every source with authors,
/// year and journal, every point with finite force > 0 and value > 0, a known source, a
/// non-empty where and finger, a boolean flat_plate, read ∈ {table, text, digitised from figure
/// N}, and strictly increasing forces within each series.
/// @throws InvalidInput "FILE:/pointer: what (value)" on the first violation.
HumanFingerpadData read_human_fingerpad(const std::string& path);

}  // namespace softgrasp::io
