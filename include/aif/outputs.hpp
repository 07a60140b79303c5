// What `aif run` writes: steps.csv, candidates.csv, summary.json and the final maps in ROS
// map_server format. Files are written under a temporary name and renamed when complete, so
// a failed or interrupted run leaves no half-written output.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/episode.hpp"
#include "aif/temp_paths.hpp"

namespace aif {

// Shortest text that reads back to exactly the same double ("0.1", "1e-05", "nan").
std::string format_double(double x);

// A file written as `<path>.tmp` and renamed to `<path>` by commit(); removed if never
// committed, or on SIGINT and SIGTERM (temp_paths.hpp). Every output file of aif is written by
// one (or, for the renderer's PNG files and video, checked and registered the same way).
// `path` is checked first (check_output_file): only a regular file is ever replaced, never a
// device, FIFO, socket, folder or mount point; the check runs again just before the rename.
// Throws InputError when the path is wrong (no such folder, a folder or a device in the way,
// no permission), IoError when the system fails (a full disk), see throw_file_error.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(const std::string& text);
  void write(const char* data, size_t size);
  void commit();

 private:
  std::string path_, target_, tmp_;  // as given, as renamed to (a link's target), the temporary
  std::FILE* file_ = nullptr;
  TempPath temp_;
};

// steps.csv: one row per control step; the columns of README.md "Outputs".
std::string steps_csv_header(const Planner& planner);
void append_steps_csv_row(std::string& out, const StepRecord& r, const Planner& planner);

// candidates.csv: one row per candidate per planned step (raw and weighted voice scores).
std::string candidates_csv_header(const Planner& planner);
void append_candidates_csv_rows(std::string& out, const StepRecord& r, const Planner& planner);

nlohmann::ordered_json summary_to_json(const EpisodeSummary& s, double wall_time_s);
nlohmann::ordered_json params_to_json(const MotionParams& p);

// The final maps as 8-bit PGM (row 0 = top = largest y) plus map.yaml for the occupancy map:
// map.pgm/map.yaml (occupancy, white = free), uncertainty.pgm (white = certain),
// visits.pgm (white = unvisited).
void write_maps(const std::string& dir, const Belief& belief);
std::string pgm_image(const GridGeometry& g, const std::vector<double>& values, double lo,
                      double hi, bool invert);

}  // namespace aif
