// Colours shared by the 3D renderer, the panel and the top-down figures, so a phase or a voice
// has the same colour everywhere. Linear RGB in [0, 1].
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "aif/phase.hpp"
#include "voices/voice_names.hpp"

namespace aif::render::palette {

using Rgb = std::array<float, 3>;

// The robot's body and the object: distinct hues the render test looks for.
inline constexpr Rgb kRobotBody{0.16f, 0.36f, 0.86f};   // blue
inline constexpr Rgb kRobotTrim{0.85f, 0.87f, 0.90f};   // light grey (arm, sensor head)
inline constexpr Rgb kFingers{0.20f, 0.20f, 0.22f};
inline constexpr Rgb kWheels{0.10f, 0.10f, 0.11f};
inline constexpr Rgb kObject{0.96f, 0.50f, 0.06f};      // orange
inline constexpr Rgb kHome{0.15f, 0.72f, 0.35f};        // green
inline constexpr Rgb kFurniture{0.62f, 0.47f, 0.33f};   // wood
inline constexpr Rgb kWalls{0.82f, 0.80f, 0.76f};
inline constexpr Rgb kFloor{0.74f, 0.74f, 0.72f};
inline constexpr Rgb kRayHit{0.92f, 0.12f, 0.16f};
inline constexpr Rgb kRay{1.00f, 0.30f, 0.25f};
inline constexpr Rgb kChosen{1.00f, 0.86f, 0.10f};      // chosen rollout
// The belief over the object's place (the object search): a magenta no phase, marker or map
// uses, shaded by probability on the floor (aif view) and in the top-down figure.
inline constexpr Rgb kObjectBelief{0.80f, 0.08f, 0.55f};

// Trail / path colour of a phase, in the order seek, return, grasp, post_pickup, escape: five
// of the Okabe-Ito colours (Okabe & Ito 2008, "Color Universal Design"), told apart with every
// common colour-vision deficiency; the top-down figure gives its markers the other two (sky
// blue, yellow) and black.
inline constexpr std::array<Rgb, kPhaseCount> kPhase{{
    {0.000f, 0.447f, 0.698f},  // seek: blue (0, 114, 178)
    {0.000f, 0.620f, 0.451f},  // return: bluish green (0, 158, 115)
    {0.800f, 0.475f, 0.655f},  // grasp: reddish purple (204, 121, 167)
    {0.902f, 0.624f, 0.000f},  // post_pickup: orange (230, 159, 0)
    {0.835f, 0.369f, 0.000f},  // escape: vermillion (213, 94, 0)
}};

// The paper's five voices' colours, in the order of voice_names::kPaper: a voice has its colour
// wherever it sits in planner.voices.
inline constexpr std::array<Rgb, voice_names::kPaper.size()> kVoice{{
    {0.20f, 0.63f, 0.17f},  // goal
    {0.89f, 0.10f, 0.11f},  // safety
    {0.12f, 0.47f, 0.71f},  // epistemic
    {1.00f, 0.50f, 0.00f},  // efficiency
    {0.42f, 0.24f, 0.60f},  // memory
}};

// A voice's colour: the paper's five from kVoice; any other voice (a built-in example, a Python
// voice) a colour of its own derived from its name (FNV-1a hash -> hue; fixed saturation and
// value), the same in every run and every view.
inline Rgb voice_color(std::string_view name) {
  for (size_t k = 0; k < kVoice.size(); ++k)
    if (voice_names::kPaper[k] == name) return kVoice[k];
  uint32_t h = 2166136261u;
  for (const char c : name) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
  const float hue = static_cast<float>(h % 360u) / 60.0f;  // [0, 6)
  const float s = 0.55f, v = 0.85f, c = v * s;
  const float x = c * (1.0f - std::fabs(std::fmod(hue, 2.0f) - 1.0f)), m = v - c;
  const int sector = static_cast<int>(hue);
  const Rgb rgb = sector == 0   ? Rgb{c, x, 0}
                  : sector == 1 ? Rgb{x, c, 0}
                  : sector == 2 ? Rgb{0, c, x}
                  : sector == 3 ? Rgb{0, x, c}
                  : sector == 4 ? Rgb{x, 0, c}
                                : Rgb{c, 0, x};
  return {rgb[0] + m, rgb[1] + m, rgb[2] + m};
}

}  // namespace aif::render::palette
