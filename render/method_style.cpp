#include "render/method_style.hpp"

#include <cmath>
#include <cstdio>

namespace coral::render {

std::string Colour::hex() const {
  auto byte = [](float v) { return static_cast<int>(std::lround(255.0f * std::fmin(1.0f, std::fmax(0.0f, v)))); };
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", byte(r), byte(g), byte(b));
  return text;
}

Colour methodColour(const std::string& method, int index) {
  if (method == "coral") return {0.85f, 0.1f, 0.1f};    // red: the paper's method
  if (method == "radar") return {0.15f, 0.4f, 0.95f};   // blue
  if (method == "leg") return {1.0f, 0.55f, 0.0f};      // orange
  if (method == "mono") return {0.6f, 0.25f, 0.85f};    // purple
  if (method == "ekf-rio") return {0.55f, 0.35f, 0.15f};  // brown
  static constexpr std::array<Colour, 6> kPalette = {{{0.0f, 0.6f, 0.6f}, {0.9f, 0.45f, 0.65f},
                                                      {0.5f, 0.6f, 0.1f}, {0.45f, 0.45f, 0.45f},
                                                      {0.1f, 0.25f, 0.5f}, {0.75f, 0.6f, 0.1f}}};
  return kPalette[static_cast<std::size_t>(index) % kPalette.size()];
}

}  // namespace coral::render
