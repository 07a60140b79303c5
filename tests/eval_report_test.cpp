// aif report's names and plots: runs that share a label are named by what differs between them
// (their choices, else their effective configs), never "#2" while something recorded differs;
// the clutter plots draw one point per run with its interval when the episodes' clutter is too
// narrow to bin, and say so in the plot; ticks at whole multiples of 1, 2 or 5 x 10^k; a point
// at 1.0 is drawn whole inside the frame; the SVG's words are <text>.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aif/eval/plots.hpp"
#include "aif/eval/report.hpp"
#include "cli_fixture.hpp"

namespace aif::eval {
namespace {

namespace fs = std::filesystem;
using aif::testing::slurp;

class EvalReport : public aif::testing::ScratchFixture {
 protected:
  EvalReport() : ScratchFixture("aif_report_") {}

  // A run folder: run.json from `identity` (label "aif", 4 episodes on random rooms, unless
  // given), 4 episodes of clutter `clutter`, and config.yaml holding `config_yaml`.
  fs::path make_run(const std::string& name, nlohmann::ordered_json identity, double clutter = 0.12,
                    const std::string& config_yaml = "") {
    const fs::path d = dir_ / name;
    fs::create_directories(d);
    if (!identity.contains("label")) identity["label"] = "aif";
    if (!identity.contains("episodes")) identity["episodes"] = 4;
    if (!identity.contains("scenes")) identity["scenes"] = "random";
    std::ofstream(d / "run.json") << identity.dump(2);
    std::ofstream lines(d / "episodes.jsonl");
    for (int i = 0; i < 4; ++i) {
      EpisodeMetrics m;
      m.index = i;
      m.clutter = clutter + 0.001 * i;
      m.success = true;
      m.reason = "success";
      m.spl = 0.5;
      m.soft_spl = 0.5;
      lines << metrics_to_json(m).dump() << "\n";
    }
    if (!config_yaml.empty()) std::ofstream(d / "config.yaml") << config_yaml;
    return d;
  }

  std::vector<std::string> labels_of(const std::vector<RunGroup>& groups) {
    std::vector<std::string> out;
    for (const RunGroup& g : groups) out.push_back(g.label);
    return out;
  }
};

nlohmann::ordered_json choices(const std::string& preset = "default", int max_steps = 3000) {
  return {{"preset", preset}, {"controller", "aif"}, {"ablate", nlohmann::ordered_json::array()},
          {"adapt", true},    {"calibrate", true},   {"max_steps", max_steps},
          {"set", nlohmann::ordered_json::array()},  {"config_file_fnv1a64", ""}};
}

nlohmann::ordered_json random_rooms(double clutter, double clutter_max) {
  return {{"width", 6.0}, {"obstacles", 6}, {"clutter", clutter}, {"clutter_max", clutter_max}};
}

TEST_F(EvalReport, RunsSharingALabelAreNamedByWhatDiffers) {
  // Clutter (one value, or a range as typed), the seed, the preset (under one --label).
  make_run("a", {{"choices", choices()}, {"random_scene", random_rooms(0.12, 0.12)}, {"seed", 0}});
  make_run("b", {{"choices", choices()}, {"random_scene", random_rooms(0.3, 0.3)}, {"seed", 0}});
  make_run("c", {{"choices", choices()}, {"random_scene", random_rooms(0.04, 0.3)}, {"seed", 0}});
  EXPECT_EQ(labels_of(load_runs({(dir_ / "a").string(), (dir_ / "b").string(), (dir_ / "c").string()})),
            (std::vector<std::string>{"aif clutter=0.12", "aif clutter=0.3", "aif clutter=0.04:0.3"}));
  make_run("s1", {{"choices", choices()}, {"seed", 1}});
  make_run("s2", {{"choices", choices()}, {"seed", 2}});
  EXPECT_EQ(labels_of(load_runs({(dir_ / "s1").string(), (dir_ / "s2").string()})),
            (std::vector<std::string>{"aif seed=1", "aif seed=2"}));
  make_run("p1", {{"label", "mine"}, {"choices", choices("default")}});
  make_run("p2", {{"label", "mine"}, {"choices", choices("paper")}});
  const auto presets = load_runs({(dir_ / "p1").string(), (dir_ / "p2").string()});
  EXPECT_EQ(labels_of(presets), (std::vector<std::string>{"mine preset=default", "mine preset=paper"}));
  EXPECT_EQ(presets[1].slug, "mine-preset-paper");
  // Different labels stay as they are.
  make_run("r", {{"label", "reactive"}, {"choices", choices()}, {"seed", 1}});
  EXPECT_EQ(labels_of(load_runs({(dir_ / "s1").string(), (dir_ / "r").string()})),
            (std::vector<std::string>{"aif", "reactive"}));
}

TEST_F(EvalReport, ConfigFilesOfDifferentContentAreNamedByTheirEntries) {
  nlohmann::ordered_json one = choices(), two = choices();
  one["config_file_fnv1a64"] = "1111";
  two["config_file_fnv1a64"] = "2222";
  make_run("one", {{"choices", one}, {"config_digest", "aa"}}, 0.12, "voices:\n  goal:\n    weight: 2.5\n");
  make_run("two", {{"choices", two}, {"config_digest", "bb"}}, 0.12, "voices:\n  goal:\n    weight: 1.5\n");
  EXPECT_EQ(labels_of(load_runs({(dir_ / "one").string(), (dir_ / "two").string()})),
            (std::vector<std::string>{"aif voices.goal.weight=2.5", "aif voices.goal.weight=1.5"}));
  // Nothing recorded differs but the config's digest (no config.yaml to compare): "#2".
  make_run("x", {{"choices", choices()}, {"config_digest", "aa"}});
  make_run("y", {{"choices", choices()}, {"config_digest", "bb"}});
  EXPECT_EQ(labels_of(load_runs({(dir_ / "x").string(), (dir_ / "y").string()})),
            (std::vector<std::string>{"aif", "aif #2"}));
}

TEST(PlotTicks, WholeMultiplesOfOneTwoOrFive) {
  const std::vector<double> t = plot_ticks(0.05, 0.30);
  ASSERT_EQ(t.size(), 6u);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k], static_cast<double>(k + 1) * 0.05) << k;
  EXPECT_EQ(plot_ticks(0.0, 1.0), (std::vector<double>{0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
  for (const auto& [lo, hi] : {std::pair{0.0, 0.65}, {0.11, 0.13}, {0.0, 37.0}, {0.05, 0.2}}) {
    const double step = tick_step(lo, hi);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << lo << " " << hi << ": step " << step;
    for (const double v : plot_ticks(lo, hi)) {
      EXPECT_GE(v, lo - 1e-12);
      EXPECT_LE(v, hi + 1e-12);
      EXPECT_NEAR(v / step, std::round(v / step), 1e-9);
    }
  }
}

TEST(PlotTicks, LogAxesTickOneTwoAndFivePerDecade) {
  EXPECT_EQ(log_plot_ticks(10.0, 300.0), (std::vector<double>{10.0, 20.0, 50.0, 100.0, 200.0}));
  EXPECT_EQ(log_plot_ticks(1.0, 1000.0), (std::vector<double>{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}));
  EXPECT_EQ(log_plot_ticks(3.0, 4.0), (std::vector<double>{3.0}));  // no tick inside: the start
  EXPECT_EQ(log_plot_ticks(0.0, 4.0), (std::vector<double>{0.0}));  // not a log range
}

// Pixels inside a plot's area (the legend's swatch is right of x = 560 in the 800 px wide plots)
// whose colour is within `tolerance` of rgb in every channel.
int plot_pixels_near(const std::string& png, int r0, int g0, int b0, int tolerance) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w - 240; ++x) {
      const auto v = *reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride + 4 * x);
      const int r = (v >> 16) & 255, g = (v >> 8) & 255, b = v & 255;
      n += std::abs(r - r0) < tolerance && std::abs(g - g0) < tolerance && std::abs(b - b0) < tolerance;
    }
  cairo_surface_destroy(s);
  return n;
}

// Pixels of a plot's first series colour (Okabe-Ito blue, 0 114 178).
int blue_pixels(const std::string& png) { return plot_pixels_near(png, 0, 114, 178, 40); }

TEST_F(EvalReport, APointAtOneIsDrawnWholeInsideTheFrame) {
  PlotSpec spec;
  spec.x_min = 0.0;
  spec.x_max = 1.0;
  PlotSeries at_one{"a", {0.5}, {1.0}, {}, {}}, at_half{"a", {0.5}, {0.5}, {}, {}};
  write_plot((dir_ / "one").string(), spec, {at_one});
  write_plot((dir_ / "half").string(), spec, {at_half});
  const int one = blue_pixels((dir_ / "one.png").string()), half = blue_pixels((dir_ / "half.png").string());
  EXPECT_GT(half, 20);
  EXPECT_GT(one, half * 9 / 10) << "the point at 1.0 is cut by the frame";
  // Without the margin (the frame at 1.0) half the dot is clipped away: what the margin prevents.
  spec.y_pad = 0.0;
  write_plot((dir_ / "flush").string(), spec, {at_one});
  EXPECT_LT(blue_pixels((dir_ / "flush.png").string()), half * 7 / 10);
}

// 3 runs of 12 episodes whose clutter all lies within 0.003 (default random rooms): one point
// per run with its interval, the note in the plot; the SVG's words are <text>.
TEST_F(EvalReport, NarrowClutterGivesOnePointPerRunAndSaysSo) {
  std::vector<RunGroup> groups;
  for (int r = 0; r < 3; ++r) {
    RunGroup g;
    g.label = g.legend = g.slug = "run" + std::to_string(r);
    g.identity = {{"label", g.label}, {"scenes", "random"}, {"episodes", 12}};
    g.expected = 12;
    for (int i = 0; i < 12; ++i) {
      EpisodeMetrics m;
      m.index = i;
      m.clutter = 0.118 + 0.00025 * i;
      m.success = i % 4 != 0;
      m.reason = m.success ? "success" : "step_cap";
      m.spl = m.success ? 0.6 : 0.0;
      g.episodes.push_back(m);
    }
    groups.push_back(g);
  }
  ReportOptions o;
  o.out = (dir_ / "report").string();
  write_report(groups, o);
  const std::string svg = slurp(dir_ / "report" / "success_vs_clutter.svg");
  EXPECT_NE(svg.find("too little spread to bin by 0.04; one point per run</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">0.10</text>"), std::string::npos) << "ticks at 0.05, 0.10, ...";
  EXPECT_EQ(svg.find("<symbol"), std::string::npos) << "glyph outlines";
  EXPECT_GT(blue_pixels((dir_ / "report" / "success_vs_clutter.png").string()), 60) << "the first run's point and interval";
  EXPECT_GT(blue_pixels((dir_ / "report" / "spl_vs_clutter.png").string()), 30);

  // Spread over bins, but too few episodes in any: one point per run as well, said so.
  for (RunGroup& g : groups)
    for (EpisodeMetrics& m : g.episodes) m.clutter = 0.02 + 0.03 * m.index;
  write_report(groups, o);
  EXPECT_NE(slurp(dir_ / "report" / "success_vs_clutter.svg").find("too few to bin; one point per run"),
            std::string::npos);
}

RunGroup group_with_entropy(const std::string& label, const std::vector<std::vector<double>>& series) {
  RunGroup g;
  g.label = g.legend = g.slug = label;
  g.identity = {{"label", label}, {"scenes", "default"}, {"episodes", static_cast<int>(series.size())}};
  g.expected = static_cast<int>(series.size());
  for (size_t i = 0; i < series.size(); ++i) {
    EpisodeMetrics m;
    m.index = static_cast<int>(i);
    m.success = true;
    m.reason = "success";
    m.spl = m.soft_spl = 0.5;
    m.object_entropy = series[i];
    g.episodes.push_back(m);
  }
  return g;
}

// The entropy over steps: the mean over the episodes at each tenth step, an episode that ended
// counting with its last value, with the 95% interval of the mean; nothing without a series.
TEST(EvalReportEntropy, MeanOverEpisodesCarriesTheLastValueOn) {
  const RunGroup g = group_with_entropy("search", {{12, 8, 4}, {12, 10, 6, 2, 1}, {12, 6}});
  const PlotSeries s = object_entropy_series(g);
  EXPECT_EQ(s.label, "search");
  EXPECT_EQ(s.x, (std::vector<double>{0, 10, 20, 30, 40}));
  EXPECT_EQ(s.y, (std::vector<double>{12, 8, 16.0 / 3.0, 4, 11.0 / 3.0}));
  ASSERT_EQ(s.lo.size(), 5u);
  ASSERT_EQ(s.hi.size(), 5u);
  EXPECT_EQ(s.lo[0], 12.0);  // every episode starts from the prior: no spread
  EXPECT_EQ(s.hi[0], 12.0);
  for (size_t k = 1; k < 5; ++k) {
    EXPECT_LT(s.lo[k], s.y[k]);
    EXPECT_GT(s.hi[k], s.y[k]);
    EXPECT_GE(s.lo[k], 0.0) << "cut at 0";
    EXPECT_LE(s.hi[k], 12.0) << "cut at the run's largest entropy";
  }
  EXPECT_EQ(s.lo[4], 0.0) << "3 episodes at 4, 1, 6: the interval reaches below 0";
  EXPECT_EQ(s.hi[1], 12.0) << "at 8, 10, 6: above the prior's 12";
  EXPECT_TRUE(object_entropy_series(group_with_entropy("known", {{}, {}})).x.empty());
}

// Light blue: the first series' band (its colour at 0.2 over white).
int band_pixels(const std::string& png) { return plot_pixels_near(png, 204, 227, 240, 6); }

// aif report draws the plot (PNG, SVG, a line in report.md) only when some run kept the series,
// leaves the runs with the object's place given out of it and says so.
TEST_F(EvalReport, EntropyPlotOnlyForRunsWithTheObjectUnknown) {
  ReportOptions o;
  o.out = (dir_ / "known").string();
  write_report({group_with_entropy("known", {{}, {}})}, o);
  EXPECT_FALSE(fs::exists(dir_ / "known" / "object_entropy.png"));
  EXPECT_FALSE(fs::exists(dir_ / "known" / "object_entropy.svg"));
  EXPECT_EQ(slurp(dir_ / "known" / "report.md").find("object_entropy"), std::string::npos);

  o.out = (dir_ / "search").string();
  write_report({group_with_entropy("search", {{12, 8, 4}, {12, 10, 6, 2, 1}, {12, 6}}),
                group_with_entropy("known", {{}, {}})},
               o);
  ASSERT_TRUE(fs::exists(dir_ / "search" / "object_entropy.png"));
  const std::string svg = slurp(dir_ / "search" / "object_entropy.svg");
  EXPECT_NE(svg.find("Object belief entropy over steps (mean, 95% CI)</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("1 run with the object known left out</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">search</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">known</text>"), std::string::npos) << "a run without the series has no line";
  EXPECT_NE(slurp(dir_ / "search" / "report.md").find("![object belief entropy](object_entropy.png)"),
            std::string::npos);
  const std::string png = (dir_ / "search" / "object_entropy.png").string();
  EXPECT_GT(blue_pixels(png), 200) << "the mean's line";
  EXPECT_GT(band_pixels(png), 2000) << "the interval's band";
}

}  // namespace
}  // namespace aif::eval
