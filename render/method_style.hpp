#pragma once
// Fixed colours, so a method looks the same in every video and plot: the paper's Table II methods by name,
// other names (ablation variants) from a palette in the order given.
#include <array>
#include <string>

namespace coral::render {

struct Colour {
  float r = 0, g = 0, b = 0;  // 0..1
  std::string hex() const;    // "#rrggbb", for gnuplot
};

// In plots the ground truth is black; in videos white, to stand out against the ground and the sky.
inline constexpr Colour kTruthPlotColour{0.0f, 0.0f, 0.0f};
inline constexpr Colour kTruthVideoColour{1.0f, 1.0f, 1.0f};

// The video scene's lights sum to about 1.3 (ambient 0.3, head light 0.4, sun 0.6 at an angle) on a lit
// surface: decorations are given this share of their colour so that they come out as the legend's swatches.
inline constexpr float kLitGain = 0.75f;

// `index` is the method's position among the drawn methods, used for names the table does not know.
Colour methodColour(const std::string& method, int index);

// Radar points in videos: colour by status (radar_point_status.hpp).
inline constexpr Colour kRadarInlierColour{0.15f, 0.9f, 0.2f};      // kept by the decoupled RANSAC
inline constexpr Colour kRadarOutlierColour{1.0f, 0.85f, 0.1f};     // rejected by it, static
inline constexpr Colour kRadarDynamicColour{1.0f, 0.2f, 0.9f};      // on a moving actor
inline constexpr Colour kRadarElevationColour{0.1f, 0.95f, 1.0f};  // elevation measured wrong

}  // namespace coral::render
