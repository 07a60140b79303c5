// The top-down figure of an episode (topdown.png and topdown.svg of `aif run`), drawn with
// cairo: the final occupancy map, the true obstacle outlines (dashed), home (goal radius), the
// object's start, the pickup point, the path coloured by phase (Okabe-Ito, palette::kPhase) with
// the grasp on top and blocked steps marked, metric axes (ticks and labels in m), a legend and a
// caption; in the object search also the belief over the object's place (shaded) and where the
// object was first detected. The SVG holds its words as <text> (src/io/figure_text.hpp), the PNG the same words at
// the same places as glyphs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/phase.hpp"
#include "aif/scene.hpp"

namespace aif {

struct TopdownPoint {
  Vec2 position;       // plant position at the start of the step
  Phase phase = Phase::kSeek;
  bool blocked = false;
};

// The path as the loop produces it: add() every StepRecord, finish() with the final state.
struct TopdownPath {
  std::vector<TopdownPoint> points;
  std::optional<Vec2> pickup;  // where the robot was when it first held the object
  std::optional<Vec2> end;
  // The object search (task.object_known false; empty otherwise): the belief over the object's
  // place as it was just before the detector first reported the object (after the step before
  // that one; the prior when it did so in the first step), or at the end if it never did. The
  // moment the figure shows: what the search had ruled out when it found the object. Later the
  // belief collapses onto the object and shows nothing of the search. Row-major on the belief
  // map's grid.
  std::vector<double> object_belief;
  std::optional<Vec2> detection;  // where the robot was in the step of the first detection

  void add(const StepRecord& r);
  // add(r), and the object search's part from the episode as it is after the step.
  void add(const StepRecord& r, const Episode& episode);
  void finish(const Episode& episode);
};

struct TopdownFigure {
  const Scene& scene;
  const Config& config;
  const Belief& belief;
  Vec2 home, object_start;
  const TopdownPath& path;
  std::string caption;  // e.g. "seed 3: success in 340 steps"
};

// Pixel size of the PNG for a scene (the SVG has the same size in points): the room at up to
// 120 px/m (less for rooms longer than about 17 m, so no side passes 2000 px) with its axes left
// of and below it, the legend column to its right, and at least the legend's and the caption's
// height for short rooms.
struct TopdownSize {
  int width = 0, height = 0;
  double pixels_per_metre = 0.0;
  double room_left = 0.0;    // the room's left edge, x = 0 m (px)
  double room_top = 0.0;     // the room's top edge, y = its height (px)
  double legend_x = 0.0;     // left edge of the legend column (px)
  double caption_top = 0.0;  // the caption's area starts here, below the whole legend (px)
};
// `object_search`: the legend has the object belief's key too (a figure whose path has an
// object_belief).
TopdownSize topdown_size(const Scene& scene, bool object_search = false);

// The figure as PNG / SVG bytes.
std::string topdown_png(const TopdownFigure& figure);
std::string topdown_svg(const TopdownFigure& figure);

// Writes dir/topdown.png and dir/topdown.svg, each through a temporary file renamed when
// complete (AtomicFile).
void write_topdown(const std::string& dir, const TopdownFigure& figure);

// The figure for a finished episode (its summary()), with `path` recorded step by step.
void write_topdown(const std::string& dir, const Episode& episode, const EpisodeSummary& summary,
                   const TopdownPath& path);

}  // namespace aif
