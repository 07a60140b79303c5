// The top-down figure's label placer: the markers' names where they overlap least.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "io/topdown_canvas.hpp"

namespace aif::topdown {

// Places the markers' names (home, object, pickup), each at one of 16 spots around its marker
// (8 directions, near and a little farther), all three chosen together: the placement that
// overlaps least, first the room's walls, then the other names and the markers, then the home
// disc, then the path points under the names; near spots and the right-hand side win ties.
class LabelPlacer {
 public:
  LabelPlacer(const Canvas& c, FigureText& text) : cr_(c.cr), text_(text) {
    room_ = Box{c.px(0) + 3, c.py(c.f.scene.height) + 3, c.room_right() - 3, c.room_bottom() - 3};
    for (const TopdownPoint& p : c.f.path.points) path_.push_back({c.px(p.position.x), c.py(p.position.y)});
  }
  // Markers no name may cover; `soft`: a name may, at a cost (home's disc, under which the
  // object may lie).
  void block(double x, double y, double r, bool soft = false) {
    (soft ? soft_ : hard_).push_back(Box{x - r, y - r, x + r, y + r});
  }
  void add(const std::string& name, double x, double y, double r) { names_.push_back({name, x, y, r}); }

  void place() {
    std::vector<std::vector<std::pair<Label, double>>> options;  // per name: spots and their costs
    for (const Name& n : names_) options.push_back(spots(n));
    std::vector<size_t> pick(names_.size(), 0), best = pick;
    double best_cost = 1e300;
    // At most 16^3 = 4096 placements.
    for (;;) {
      double cost = 0.0;
      for (size_t i = 0; i < pick.size(); ++i) {
        cost += options[i][pick[i]].second;
        for (size_t j = 0; j < i; ++j)
          if (text_.box(options[i][pick[i]].first).overlaps(text_.box(options[j][pick[j]].first), 2.0)) cost += 1e4;
      }
      if (cost < best_cost) best_cost = cost, best = pick;
      size_t i = 0;
      while (i < pick.size() && ++pick[i] == options[i].size()) pick[i++] = 0;
      if (i == pick.size()) break;
    }
    for (size_t i = 0; i < best.size(); ++i) {
      const Label& l = options[i][best[i]].first;
      // A name at a far spot gets a thin leader from its marker, so it is not read as the
      // name of a nearer one.
      if (best[i] >= 8) leader(names_[i], text_.box(l));
      text_.add(l);
    }
  }

 private:
  struct Name {
    std::string text;
    double x, y, r;
  };

  // From the marker's edge to 2 px short of the box's nearest point.
  void leader(const Name& n, const Box& b) const {
    const double tx = std::clamp(n.x, b.x0, b.x1), ty = std::clamp(n.y, b.y0, b.y1);
    const double dx = tx - n.x, dy = ty - n.y, d = std::hypot(dx, dy);
    if (d < n.r + 4.0) return;
    cairo_move_to(cr_, n.x + dx / d * (n.r + 1.0), n.y + dy / d * (n.r + 1.0));
    cairo_line_to(cr_, tx - dx / d * 2.0, ty - dy / d * 2.0);
    cairo_set_source_rgb(cr_, kInk, kInk, kInk);
    cairo_set_line_width(cr_, 0.9);
    cairo_stroke(cr_);
  }

  std::vector<std::pair<Label, double>> spots(const Name& n) const {
    static constexpr double kDirections[8][2] = {{1, 0},  {0, 1},   {-1, 0}, {0, -1},
                                                 {1, -1}, {-1, -1}, {1, 1},  {-1, 1}};
    std::vector<std::pair<Label, double>> out;
    for (const double extra : {4.0, 14.0})
      for (int k = 0; k < 8; ++k) {
        const double dx = kDirections[k][0], dy = kDirections[k][1];
        const double gap = n.r + extra, diag = dx != 0 && dy != 0 ? 0.7071 : 1.0;
        Label l = centred(text_, n.text, n.x + dx * gap * diag, n.y + dy * gap * diag,
                          dx > 0 ? Align::kStart : dx < 0 ? Align::kEnd : Align::kMiddle, kMarkerFont);
        // Above or below: the whole box clears the spot.
        const Box b0 = text_.box(l);
        if (dy != 0) l.y += dy * 0.5 * (b0.y1 - b0.y0);
        l.halo = true;
        const Box b = text_.box(l);
        double cost = k * 0.01 + (extra > 5.0 ? 0.5 : 0.0);
        if (b.x0 < room_.x0 || b.y0 < room_.y0 || b.x1 > room_.x1 || b.y1 > room_.y1) cost += 1e6;
        for (const Box& m : hard_)
          if (b.overlaps(m, 1.0)) cost += 1e4;
        for (const Box& m : soft_)
          if (b.overlaps(m)) cost += 20.0;
        for (const auto& [px, py] : path_)
          if (px > b.x0 - 2 && px < b.x1 + 2 && py > b.y0 - 2 && py < b.y1 + 2) cost += 1.0;
        out.emplace_back(l, cost);
      }
    return out;
  }

  cairo_t* cr_;
  FigureText& text_;
  Box room_;
  std::vector<Box> hard_, soft_;
  std::vector<Name> names_;
  std::vector<std::pair<double, double>> path_;
};

}  // namespace aif::topdown
