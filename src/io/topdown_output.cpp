// The top-down figure as PNG and SVG bytes, and its files.
#include <cairo-svg.h>
#include <cairo.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "aif/outputs.hpp"
#include "aif/topdown.hpp"
#include "io/topdown_canvas.hpp"

namespace aif {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

using topdown::draw;
using topdown::FigureText;

std::string topdown_png(const TopdownFigure& f) {
  const TopdownSize s = topdown_size(f.scene, !f.path.object_belief.empty());
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  FigureText text;
  draw(cr, f, text);
  text.draw(cr);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  std::string out;
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(surface, append, &out);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("topdown.png (" + std::to_string(s.width) + " x " + std::to_string(s.height) +
                             " px): cairo: " + cairo_status_to_string(st));
  return out;
}

std::string topdown_svg(const TopdownFigure& f) {
  const TopdownSize s = topdown_size(f.scene, !f.path.object_belief.empty());
  std::string out;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &out, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  FigureText text;
  draw(cr, f, text);  // the shapes; the words are written as <text> below
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("topdown.svg: cairo: ") + cairo_status_to_string(st));
  return text.insert_into_svg(out);
}

void write_topdown(const std::string& dir, const TopdownFigure& f) {
  namespace fs = std::filesystem;
  for (const char* name : {"topdown.png", "topdown.svg"}) {
    const std::string bytes = std::strcmp(name, "topdown.png") == 0 ? topdown_png(f) : topdown_svg(f);
    AtomicFile file((fs::path(dir) / name).string());
    file.write(bytes);
    file.commit();
  }
}

void write_topdown(const std::string& dir, const Episode& e, const EpisodeSummary& s,
                   const TopdownPath& path) {
  char head[96];
  std::snprintf(head, sizeof head, "seed %llu: %s, %d steps",
                static_cast<unsigned long long>(s.seed), s.reason().c_str(), s.steps);
  std::string caption = head;
  if (path.detection) caption += "; first seen in step " + std::to_string(s.detection_step);
  const TopdownFigure f{e.scene(), e.config(), e.belief(), s.home, s.object_start, path, caption};
  write_topdown(dir, f);
}

}  // namespace aif
