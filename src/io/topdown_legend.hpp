// The top-down figure's legend column: the key to the path, the markers and the maps, then the
// caption.
#pragma once

#include "io/topdown_canvas.hpp"

namespace aif::topdown {

void draw_legend(const Canvas& c, FigureText& text);

}  // namespace aif::topdown
