#include "aif/render/panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "aif/config.hpp"
#include "io/palette.hpp"
#include "episode/episode_state.hpp"

namespace aif::render {

int panel_width(int image_width) {
  return std::clamp(static_cast<int>(std::lround(0.3 * image_width)), 240, 380);
}

Viewport scene_viewport(int width, int height, bool with_panel) {
  const int pw = with_panel ? std::min(panel_width(width), width - 1) : 0;
  return Viewport{0, 0, width - pw, height};
}

std::string speed_label(int index) {
  if (index < 0 || index >= kSpeedCount) return "?";
  if (kSpeeds[index] <= 0.0) return "max";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%gx", kSpeeds[index]);
  return buf;
}

int slower_speed(int index) { return std::clamp(index - 1, 0, kSpeedCount - 1); }
int faster_speed(int index) { return std::clamp(index + 1, 0, kSpeedCount - 1); }

namespace {

ImU32 color(const palette::Rgb& c, float a = 1.0f) {
  return ImGui::GetColorU32(ImVec4(c[0], c[1], c[2], a));
}

// A palette colour as text on the dark panel: lifted a third of the way to white, so the darker
// Okabe-Ito hues (the seek blue, the escape vermillion) read as well as the light ones.
ImVec4 on_panel(const palette::Rgb& c) {
  const auto lift = [](float x) { return x + (1.0f - x) / 3.0f; };
  return ImVec4(lift(c[0]), lift(c[1]), lift(c[2]), 1.0f);
}

// The primitive's label from the config table (include/aif/config.def), else its name.
const char* short_name(const std::string& primitive) {
  for (const PrimitiveEntry& p : kPrimitiveTable)
    if (primitive == p.name) return p.label;
  return primitive.c_str();
}

void section(const char* title) {
  ImGui::Spacing();
  ImGui::PushTextWrapPos(0.0f);  // a narrow panel wraps the title rather than cut it
  ImGui::TextDisabled("%s", title);
  ImGui::PopTextWrapPos();
  ImGui::Separator();
}

// The right edge of the window's content (screen coordinates).
float content_right() { return ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x; }

// Text that flows: on the line of the item before it (`first`: always a new line) when it fits
// there, else on a new line; wrapped at the panel's edge when one line cannot hold it. So a long
// value (a 20-digit seed, an active escape and grasp at once) moves down instead of being cut
// off at the panel's right edge.
void flow(const std::string& text, bool first, const ImVec4* colour = nullptr, bool disabled = false) {
  const float w = ImGui::CalcTextSize(text.c_str()).x;
  const float gap = 2.0f * ImGui::GetStyle().ItemSpacing.x;
  if (!first && ImGui::GetItemRectMax().x + gap + w <= content_right()) ImGui::SameLine(0.0f, gap);
  const ImVec4 c = colour ? *colour : ImGui::GetStyleColorVec4(disabled ? ImGuiCol_TextDisabled : ImGuiCol_Text);
  ImGui::PushStyleColor(ImGuiCol_Text, c);
  if (ImGui::GetCursorScreenPos().x + w > content_right()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
  } else {
    ImGui::TextUnformatted(text.c_str());
  }
  ImGui::PopStyleColor();
}

std::string format(const char* fmt, ...) IM_FMTARGS(1);
std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

// Stacked bars: positive weighted terms stacked up from zero, negative ones down; a white tick
// at each candidate's total; the chosen candidate outlined in yellow.
void voice_chart(const Episode& e, const StepRecord* last, float height) {
  const Evaluation& ev = e.planner().last_evaluation();
  const auto& voices = e.planner().voices();
  const auto& prims = e.planner().primitives();
  const bool fresh = last && (last->planned || last->observed);
  const float width = ImGui::GetContentRegionAvail().x;
  const float label_h = 14.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), ImGui::GetColorU32(ImVec4(0.1f, 0.1f, 0.12f, 1.0f)));
  if (ev.candidates == 0) {
    dl->AddText(ImVec2(o.x + 6, o.y + 6), ImGui::GetColorU32(ImGuiCol_TextDisabled), "no planning step yet");
    ImGui::Dummy(ImVec2(width, height + label_h));
    return;
  }
  double pos_max = 0, neg_max = 0;
  for (size_t k = 0; k < ev.candidates; ++k) {
    double pos = 0, neg = 0;
    for (size_t m = 0; m < ev.voices; ++m) (ev.weighted(k, m) > 0 ? pos : neg) += ev.weighted(k, m);
    pos_max = std::max(pos_max, pos);
    neg_max = std::max(neg_max, -neg);
  }
  const double range = std::max(pos_max + neg_max, 1e-9);
  const float pad = 4.0f;
  const float zero_y = o.y + pad + static_cast<float>(pos_max / range) * (height - 2 * pad);
  const float px_per_unit = static_cast<float>((height - 2 * pad) / range);
  const float slot = width / static_cast<float>(ev.candidates);
  const float alpha = fresh ? 1.0f : 0.35f;
  std::vector<palette::Rgb> colors;  // by voice name, not position
  for (size_t m = 0; m < std::max(ev.voices, voices.size()); ++m)
    colors.push_back(palette::voice_color(m < voices.size() ? voices[m]->name() : ""));
  for (size_t k = 0; k < ev.candidates; ++k) {
    const float x0 = o.x + slot * k + 0.12f * slot, x1 = o.x + slot * (k + 1) - 0.12f * slot;
    float up = zero_y, down = zero_y;
    for (size_t m = 0; m < ev.voices; ++m) {
      const float h = static_cast<float>(ev.weighted(k, m)) * px_per_unit;
      const ImU32 c = color(colors[m], alpha);
      if (h > 0) {
        dl->AddRectFilled(ImVec2(x0, up - h), ImVec2(x1, up), c);
        up -= h;
      } else if (h < 0) {
        dl->AddRectFilled(ImVec2(x0, down), ImVec2(x1, down - h), c);
        down -= h;
      }
    }
    const float ty = zero_y - static_cast<float>(ev.total[k]) * px_per_unit;
    dl->AddLine(ImVec2(x0 - 2, ty), ImVec2(x1 + 2, ty), ImGui::GetColorU32(ImVec4(1, 1, 1, alpha)), 2.0f);
    const bool chosen = fresh && static_cast<int>(k) == last->primitive;
    if (chosen)
      dl->AddRect(ImVec2(x0 - 3, o.y + 1), ImVec2(x1 + 3, o.y + height - 1), color(palette::kChosen), 0.0f, 0, 2.0f);
    const char* name = k < prims.size() ? short_name(prims[k].name) : "?";
    const ImVec2 ts = ImGui::CalcTextSize(name);
    dl->AddText(ImVec2(o.x + slot * (k + 0.5f) - 0.5f * ts.x, o.y + height + 1),
                chosen ? color(palette::kChosen) : ImGui::GetColorU32(ImGuiCol_Text), name);
  }
  dl->AddLine(ImVec2(o.x, zero_y), ImVec2(o.x + width, zero_y), ImGui::GetColorU32(ImVec4(0.6f, 0.6f, 0.6f, 1)));
  ImGui::Dummy(ImVec2(width, height + label_h));
  // Legend: a swatch as wide as a short word and the voice's whole name, flowing onto a second
  // line when the panel is narrow.
  const float sw = 16.0f, sh = ImGui::GetTextLineHeight() - 3.0f;
  for (size_t m = 0; m < voices.size(); ++m) {
    const std::string& n = voices[m]->name();
    const float w = sw + 3.0f + ImGui::CalcTextSize(n.c_str()).x;
    if (m > 0 && ImGui::GetItemRectMax().x + 10.0f + w <= content_right()) ImGui::SameLine(0.0f, 10.0f);
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 2), ImVec2(p.x + sw, p.y + 2 + sh), color(colors[m]));
    ImGui::Dummy(ImVec2(sw, sh));
    ImGui::SameLine(0.0f, 3.0f);
    ImGui::TextUnformatted(n.c_str());
  }
}

// The policy posterior q = softmax(-precision * J) of the same step, one bar per candidate on
// a 0-1 scale (planner.precision set); the executed candidate outlined in yellow.
void posterior_chart(const Episode& e, const StepRecord* last, float height) {
  const Evaluation& ev = e.planner().last_evaluation();
  const bool fresh = last && (last->planned || last->observed);
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), ImGui::GetColorU32(ImVec4(0.1f, 0.1f, 0.12f, 1.0f)));
  const float slot = width / static_cast<float>(std::max<size_t>(ev.q.size(), 1));
  const float alpha = fresh ? 1.0f : 0.35f;
  const float pad = 2.0f;
  for (size_t k = 0; k < ev.q.size(); ++k) {
    const float x0 = o.x + slot * k + 0.12f * slot, x1 = o.x + slot * (k + 1) - 0.12f * slot;
    const float top = o.y + height - pad - static_cast<float>(ev.q[k]) * (height - 2 * pad);
    dl->AddRectFilled(ImVec2(x0, top), ImVec2(x1, o.y + height - pad),
                      ImGui::GetColorU32(ImVec4(0.55f, 0.75f, 0.95f, alpha)));
    if (fresh && static_cast<int>(k) == last->primitive)
      dl->AddRect(ImVec2(x0 - 3, o.y + 1), ImVec2(x1 + 3, o.y + height - 1), color(palette::kChosen), 0.0f, 0, 2.0f);
  }
  ImGui::Dummy(ImVec2(width, height));
}

// One learned parameter over the steps so far against the true plant's (dashed), both as
// series: a faults.plant_change moves the plant mid-episode, and the plot shows the model
// following it.
void param_plot(const char* name, const History& h, double MotionParams::*field, float height) {
  const auto& steps = h.steps();
  // Index 0 is the start (before any step), i > 0 the state after step i - 1.
  const size_t n = steps.size() + 1;
  auto model = [&](size_t i) { return i == 0 ? h.initial_model().*field : steps[i - 1].model.*field; };
  auto plant = [&](size_t i) { return i == 0 ? h.initial_plant().*field : steps[i - 1].plant.*field; };
  ImGui::Text("%-6s %.3f", name, model(n - 1));
  ImGui::SameLine();
  ImGui::TextDisabled("plant %.3f", plant(n - 1));
  if (height <= 0.0f) return;  // no room for the plot: the values alone
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), ImGui::GetColorU32(ImVec4(0.1f, 0.1f, 0.12f, 1)));
  double lo = std::min(model(0), plant(0)), hi = std::max(model(0), plant(0));
  for (const HistoryStep& s : steps) {
    lo = std::min({lo, s.model.*field, s.plant.*field});
    hi = std::max({hi, s.model.*field, s.plant.*field});
  }
  // At least +/-5 % of the plant's value, so learning noise does not fill the plot.
  const double span = std::max({hi - lo, 0.1 * std::fabs(plant(n - 1)), 1e-6}) * 1.15;
  const double mid = 0.5 * (lo + hi);
  auto y_of = [&](double v) {
    return o.y + height * static_cast<float>(0.5 - (v - mid) / span);
  };
  const float last_index = std::max(1.0f, static_cast<float>(n - 1));
  auto x_of = [&](size_t i) { return o.x + width * static_cast<float>(i) / last_index; };
  auto index_at = [&](float x) {
    return std::min(n - 1, static_cast<size_t>(std::max(0.0f, (x - o.x) / width * last_index)));
  };
  // Plant, dashed: 4 px dashes at the plant's value where each dash starts.
  for (float x = o.x; x < o.x + width; x += 8.0f) {
    const float py = y_of(plant(index_at(x)));
    dl->AddLine(ImVec2(x, py), ImVec2(std::min(x + 4.0f, o.x + width), py),
                ImGui::GetColorU32(ImVec4(0.9f, 0.9f, 0.9f, 0.8f)));
  }
  // Model: the initial value, then one point per step, at most one per pixel column.
  const size_t columns = std::max<size_t>(2, static_cast<size_t>(width));
  ImVec2 prev(o.x, y_of(model(0)));
  const size_t stride = std::max<size_t>(1, n / columns);
  for (size_t i = stride; i < n + stride; i += stride) {
    const size_t j = std::min(i, n - 1);
    const ImVec2 p(x_of(j), y_of(model(j)));
    dl->AddLine(prev, p, ImGui::GetColorU32(ImVec4(0.35f, 0.8f, 1.0f, 1.0f)), 1.5f);
    prev = p;
    if (j == n - 1) break;
  }
  ImGui::Dummy(ImVec2(width, height));
}

}  // namespace

void apply_panel_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.WindowPadding = ImVec2(8, 6);
  s.ItemSpacing = ImVec2(6, 3);
  s.FramePadding = ImVec2(5, 2);
  s.WindowBorderSize = 0.0f;
  s.Colors[ImGuiCol_WindowBg] = ImVec4(0.13f, 0.14f, 0.16f, 1.0f);
}

PanelExtent draw_panel(const PanelInput& in, int width, int height, PanelControls* controls) {
  const Episode& e = in.episode;
  const History& h = in.history;
  const StepRecord* last = h.last() ? &*h.last() : nullptr;
  const int pw = panel_width(width);
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width - pw), 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(pw), static_cast<float>(height)));
  ImGui::Begin("aif", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar);

  // Status: short items that flow, each value with its unit, none cut at the panel's edge.
  const double t = e.steps_taken() * e.config().world.dt;
  const Phase phase = last ? last->phase : Phase::kSeek;
  flow(format("seed %llu", static_cast<unsigned long long>(in.seed)), true);
  flow(format("step %d", e.steps_taken()), false);
  flow(format("t %.2f s", t), false);
  const ImVec4 phase_colour = on_panel(palette::kPhase[static_cast<size_t>(phase)]);
  flow(format("phase %s", to_string(phase)), true, &phase_colour);
  if (e.done()) {
    const ImVec4 c = e.success() ? ImVec4(0.3f, 0.9f, 0.4f, 1) : ImVec4(0.95f, 0.5f, 0.3f, 1);
    flow(e.success() ? "SUCCESS" : "step cap", false, &c);
  } else {
    flow(e.has_object() ? "carrying" : "searching", false, nullptr, true);
  }
  if (last) {
    flow(format("goal %s %.2f m", e.has_object() ? "home" : "object", last->goal_distance), true);
    flow(format("bearing %+.0f deg", rad_to_deg(last->goal_bearing)), false);
    flow("policy " + last->policy, true);
    if (last->observed) {  // someone else chose: what the planner would have
      const Evaluation& ev = e.planner().last_evaluation();
      if (ev.best >= 0 && static_cast<size_t>(ev.best) < e.planner().primitives().size())
        flow("planner's best " + e.planner().primitives()[static_cast<size_t>(ev.best)].name, false);
    }
    if (last->planned)
      flow(format("commitment %s, %d left", to_string(last->commitment), e.commitment().remaining), true);
    else
      flow(format("commitment -, %d left", e.commitment().remaining), true, nullptr, true);
    flow(format("v %.2f m/s", last->state.v), true);
    flow(format("w %+.2f rad/s", last->state.omega), false);
    flow(format("min ray %.2f m", last->min_ray), false);
  } else {
    flow("not started", true, nullptr, true);
  }
  // The object search: how much the belief over the object's place still leaves open, and
  // when the detector first reported the object (steps.csv's object_entropy and
  // steps_to_detection).
  if (e.state().search) {
    const ImVec4 belief_colour = on_panel(palette::kObjectBelief);
    flow(format("object belief %.2f bits", e.state().search->belief.entropy_bits), true, &belief_colour);
    const int seen = e.state().summary.detection_step;
    if (seen >= 0)
      flow(format("steps_to_detection %d", seen), false);
    else
      flow("steps_to_detection -", false, nullptr, true);
  }
  const EscapeRoutine& esc = e.escape();
  const ImVec4 escape_colour = on_panel(palette::kPhase[static_cast<size_t>(Phase::kEscape)]);
  if (esc.active())
    flow(format("escape %s (step %d)", to_string(esc.stage), esc.step), true, &escape_colour);
  else
    flow("escape idle", true, nullptr, true);
  const GraspRoutine& g = e.grasp();
  const ImVec4 grasp_colour = on_panel(palette::kPhase[static_cast<size_t>(Phase::kGrasp)]);
  if (g.active())
    flow(format("grasp %s", to_string(g.stage)), false, &grasp_colour);
  else
    flow("grasp idle", false, nullptr, true);

  if (controls) {
    section("controls");
    if (ImGui::Button(controls->paused ? "Resume (space)" : "Pause (space)")) controls->paused = !controls->paused;
    ImGui::SameLine();
    if (ImGui::Button("Step (n)")) controls->step_once = true;
    ImGui::SameLine();
    if (ImGui::Button("Restart (r)")) controls->restart = true;
    const std::string label = speed_label(controls->speed);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    ImGui::SliderInt("speed (-/+)", &controls->speed, 0, kSpeedCount - 1, label.c_str());
    // Seeds are 64-bit (--seed takes any uint64): an int field would truncate them.
    const uint64_t one = 1, hundred = 100;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    ImGui::InputScalar("next seed", ImGuiDataType_U64, &controls->next_seed, &one, &hundred, "%llu");
    if (controls->camera) {
      int m = static_cast<int>(*controls->camera);
      ImGui::TextUnformatted("camera");
      ImGui::SameLine();
      ImGui::RadioButton("follow 1", &m, 0);
      ImGui::SameLine();
      ImGui::RadioButton("orbit 2", &m, 1);
      ImGui::SameLine();
      ImGui::RadioButton("top 3", &m, 2);
      *controls->camera = static_cast<CameraMode>(m);
    }
    if (controls->overlays) {
      Overlays& ov = *controls->overlays;
      ImGui::Checkbox("rays (l)", &ov.rays);
      ImGui::SameLine();
      ImGui::Checkbox("rollouts (p)", &ov.rollouts);
      ImGui::SameLine();
      ImGui::Checkbox("trail (t)", &ov.trail);
      int m = static_cast<int>(ov.map);
      ImGui::TextUnformatted("map");
      ImGui::SameLine();
      ImGui::RadioButton("off", &m, 0);
      ImGui::SameLine();
      ImGui::RadioButton("occ o", &m, 1);
      ImGui::SameLine();
      ImGui::RadioButton("unc u", &m, 2);
      ImGui::SameLine();
      ImGui::RadioButton("vis v", &m, 3);
      // The object search's belief, where there is one; on its own line when the row is full.
      if (e.state().search) {
        const float w = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize("obj b").x;
        if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w <= content_right()) ImGui::SameLine();
        ImGui::RadioButton("obj b", &m, 4);
      }
      ov.map = static_cast<FloorMap>(m);
    }
    if (controls->render_fps > 0) ImGui::TextDisabled("%.0f fps", controls->render_fps);
  }

  section(last && last->observed ? "voices: weighted J by candidate (outlined: the choice made)"
          : last && !last->planned ? "voices (weighted; a routine acts)"
                                   : "voices: weighted J by candidate");
  // The chart: a fifth of the image's height, less where what follows it would not fit below
  // (its labels, a two-line legend, the parameters' heading and five rows with 8 px plots).
  {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float line = ImGui::GetTextLineHeight() + st.ItemSpacing.y;
    // With a policy precision, the posterior's strip below the legend: a heading and 24 px.
    const bool posterior = e.planner().last_evaluation().has_posterior();
    const float posterior_h = 24.0f;
    const float below = 14.0f + 2.0f * line + (line + 2.0f * st.ItemSpacing.y + 1.0f) + 5.0f * (line + 8.0f + st.ItemSpacing.y) +
                        (posterior ? line + 2.0f * st.ItemSpacing.y + 1.0f + posterior_h : 0.0f);
    const float chart_h = std::clamp(std::min(0.2f * static_cast<float>(height), ImGui::GetContentRegionAvail().y - below),
                                     30.0f, 118.0f);
    voice_chart(e, last, chart_h);
    if (posterior) {
      const Evaluation& ev = e.planner().last_evaluation();
      section(format(last && last->observed ? "planner's q: beta %g, H %.2f nats" : "posterior q: beta %g, H %.2f nats",
                     *e.planner().precision(), ev.entropy).c_str());
      posterior_chart(e, last, posterior_h);
    }
  }

  // The five parameter plots share what height is left (between 8 and 30 px each), so the panel
  // ends inside the image; in an image too short even for that (under about 480 px) the last
  // parameters lose their plots, then their lines, whole, rather than run past the bottom.
  section("learned model vs plant");
  const ImGuiStyle& st = ImGui::GetStyle();
  const float line = ImGui::GetTextLineHeight() + st.ItemSpacing.y;
  const float row = line + st.ItemSpacing.y;
  const float plot_h = std::clamp(std::floor(ImGui::GetContentRegionAvail().y / 5.0f - row), 8.0f, 30.0f);
  const std::pair<const char*, double MotionParams::*> params[] = {{"a_v", &MotionParams::a_v},
                                                                    {"b_v", &MotionParams::b_v},
                                                                    {"a_w", &MotionParams::a_w},
                                                                    {"b_w", &MotionParams::b_w},
                                                                    {"d_turn", &MotionParams::d_turn}};
  for (const auto& [name, field] : params) {
    const float avail = ImGui::GetContentRegionAvail().y;
    if (avail < line - st.ItemSpacing.y) break;
    param_plot(name, h, field, avail >= row + plot_h ? plot_h : 0.0f);
  }

  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  PanelExtent extent;
  extent.used_right = window->DC.CursorMaxPos.x;
  extent.used_bottom = window->DC.CursorMaxPos.y;
  extent.right = window->WorkRect.Max.x;
  extent.bottom = window->Pos.y + window->Size.y - st.WindowPadding.y;
  ImGui::End();
  return extent;
}

OffscreenImGui::OffscreenImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  apply_panel_style();
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

OffscreenImGui::~OffscreenImGui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void OffscreenImGui::new_frame(int width, int height, double dt) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = static_cast<float>(dt > 0 ? dt : 1.0 / 30.0);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void OffscreenImGui::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace aif::render
