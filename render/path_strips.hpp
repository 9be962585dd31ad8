#pragma once
// The drawn paths as one OpenGL line strip each, drawn after MuJoCo's render into its frame and depth
// buffer. As MuJoCo line geoms, every segment cost a draw call in each of the renderer's passes (several
// hundred per frame late in a 300-s run); a strip is one.
#include <vector>

#include "render/method_style.hpp"

namespace coral::render {

// A path's colour as drawn. MuJoCo drew paths as unlit line geoms, twice: in its colour pass and again,
// added, in its shadow pass, at kLitGain of the colour each time; the strips keep that look.
Colour pathColour(const Colour& c);

struct PathStrip {
  std::vector<float> xyz;  // the vertices, world frame, 3 floats each
  Colour colour;           // as drawn: MuJoCo's lines are unlit, so this is the pixels' colour
};

// Draws the strips with the projection and view MuJoCo's mjr_render left current (its camera's), tested
// against its depth buffer as its own line geoms are; `width` in pixels. Leaves lighting as it found it.
void drawPathStrips(const std::vector<PathStrip>& strips, float width);

}  // namespace coral::render
