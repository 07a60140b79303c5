// The top-down figure's drawing surface and layout, shared by its parts: the room and the path
// (topdown.cpp), the markers (topdown_markers.cpp), the label placer (topdown_labels.hpp), the
// legend (topdown_legend.cpp) and the PNG and SVG output (topdown_output.cpp).
#pragma once

#include <cairo.h>

#include <string>
#include <utility>

#include "io/palette.hpp"
#include "aif/topdown.hpp"
#include "io/figure_text.hpp"

namespace aif::topdown {

namespace palette = render::palette;
using figure::Align;
using figure::Box;
using figure::FigureText;
using figure::Font;
using figure::Label;

inline constexpr double kPixelsPerMetre = 120.0;  // for rooms up to kMaxRoomPixels / 120 m (16.7 m)
// The room's longest side in pixels at most: a 300 m room at 120 px/m would pass cairo's
// 32767 px limit and allocate hundreds of MB; a smaller scale keeps the figure readable.
inline constexpr double kMaxRoomPixels = 2000.0;
// Around the room: the y axis (tick labels and "y (m)") on the left, the x axis below.
inline constexpr double kRoomLeft = 60.0;
inline constexpr double kRoomTop = 16.0;
inline constexpr double kBelowRoom = 52.0;
inline constexpr double kTickLength = 5.0;
inline constexpr double kLegendGap = 28.0;    // room edge to legend column
inline constexpr double kLegendWidth = 176.0; // the column, with the right margin
inline constexpr double kRightMargin = 8.0;

// The legend's layout (px): draw_legend steps through these, and topdown_size reserves their
// sum, so a short room still has a figure tall enough for the whole key and the caption.
inline constexpr double kHeadingStep = 22.0; // a bold section heading
inline constexpr double kRowStep = 21.0;     // one key row
inline constexpr double kGroupGap = 6.0;     // phases | markers
inline constexpr double kSectionGap = 8.0;   // path key | map key
inline constexpr int kMarkerRows = 7;        // blocked, start, end, pickup, object, home, obstacle
inline constexpr int kMapRows = 3;           // free, occupied, never observed
inline constexpr double kLegendHeight = 4.0 + kHeadingStep + kPhaseCount * kRowStep + kGroupGap +
                                 kMarkerRows * kRowStep + kSectionGap + kHeadingStep + kMapRows * kRowStep;
// The object search's key below the map's: the belief's shading and the first detection.
inline constexpr int kSearchRows = 2;
inline constexpr double kSearchLegendHeight = kSectionGap + kHeadingStep + kSearchRows * kRowStep;
// The belief's shading: this opacity where it is largest, falling with the square root of the
// probability relative to that (cells seen once without a detection, at the miss probability
// 0.1, still show at a third of it; cells seen often fade out).
inline constexpr double kBeliefOpacity = 0.7;
// The caption below the legend: up to kCaptionLines lines, wrapped to the column's width.
inline constexpr double kCaptionGap = 14.0;
inline constexpr double kCaptionFont = 12.0;
inline constexpr double kCaptionLineStep = 15.0;
inline constexpr int kCaptionLines = 3;
inline constexpr double kCaptionWidth = kLegendWidth - kRightMargin;

inline const Font kTickFont{12.0, false};
inline const Font kAxisFont{13.0, false};
inline const Font kHeadingFont{14.0, true};
inline const Font kKeyFont{13.0, false};
inline const Font kMarkerFont{13.0, true};

// The figure's own colours beside the phases' (palette::kPhase, Okabe-Ito): the markers take
// the two Okabe-Ito colours the phases leave (sky blue, yellow) and black, so no marker shares
// a hue with a phase.
inline constexpr palette::Rgb kHomeColour{0.337f, 0.706f, 0.914f};   // sky blue
inline constexpr palette::Rgb kObjectColour{0.941f, 0.894f, 0.259f}; // yellow
inline constexpr double kInk = 0.1;                                   // text and marker outlines
inline constexpr double kGraspWidth = 5.0;                            // the grasp segment, over the rest
inline constexpr double kPathWidth = 3.0;

struct Canvas {
  cairo_t* cr;
  const TopdownFigure& f;
  TopdownSize size;

  // Room metres -> figure pixels (y up in the room, down in the image).
  double px(double x) const { return size.room_left + x * size.pixels_per_metre; }
  double py(double y) const { return size.room_top + (f.scene.height - y) * size.pixels_per_metre; }
  double room_right() const { return px(f.scene.width); }
  double room_bottom() const { return py(0.0); }
  void rgb(const palette::Rgb& c, double a = 1.0) const { cairo_set_source_rgba(cr, c[0], c[1], c[2], a); }
  void ink() const { cairo_set_source_rgb(cr, kInk, kInk, kInk); }
};

inline figure::Rgb ink_rgb() { return {kInk, kInk, kInk}; }

// A label whose middle (vertically) is at y.
inline Label centred(const FigureText& t, std::string text, double x, double y, Align align, Font font) {
  Label l;
  l.text = std::move(text);
  l.x = x;
  l.y = y + 0.5 * t.cap_height(font);
  l.align = align;
  l.font = font;
  l.colour = ink_rgb();
  return l;
}

// The figure's shapes on `cr`, its words into `text` (drawn or written by the caller).
void draw(cairo_t* cr, const TopdownFigure& f, FigureText& text);

}  // namespace aif::topdown
