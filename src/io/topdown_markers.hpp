// The top-down figure's markers and strokes, each drawn the same in the room and in the legend.
#pragma once

#include <cairo.h>

#include "aif/phase.hpp"
#include "aif/scene.hpp"
#include "io/topdown_canvas.hpp"

namespace aif::topdown {

void home_marker(const Canvas& c, double x, double y, double r);  // the goal radius
void object_marker(const Canvas& c, double x, double y, double side);
void pickup_marker(const Canvas& c, double x, double y);
void start_marker(const Canvas& c, double x, double y);
void end_marker(const Canvas& c, double x, double y);
void detection_marker(const Canvas& c, double x, double y);
void sight_line(const Canvas& c, double x0, double y0, double x1, double y1);
void blocked_marker(const Canvas& c, double x, double y);
void path_segment(const Canvas& c, Vec2 a, Vec2 b, Phase phase, double width);
// A true obstacle's outline as the current path, and the style it is stroked in.
void obstacle_path(cairo_t* cr, const Canvas& c, const Obstacle& o);
void obstacle_style(cairo_t* cr);

}  // namespace aif::topdown
