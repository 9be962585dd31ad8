#include "render/path_strips.hpp"

#include <GL/gl.h>

#include <algorithm>

namespace coral::render {

Colour pathColour(const Colour& c) {
  auto twice = [](float v) { return std::min(1.0f, 2.0f * kLitGain * v); };
  return {twice(c.r), twice(c.g), twice(c.b)};
}

void drawPathStrips(const std::vector<PathStrip>& strips, float width) {
  const GLboolean lighting = glIsEnabled(GL_LIGHTING);
  GLfloat line_width = 1.0f;
  glGetFloatv(GL_LINE_WIDTH, &line_width);
  glDisable(GL_LIGHTING);
  glLineWidth(width);
  // Immediate mode, as MuJoCo draws its own lines: no client array, so no buffer binding of MuJoCo's
  // to step around.
  for (const PathStrip& s : strips) {
    if (s.xyz.size() < 6) continue;
    glColor4f(s.colour.r, s.colour.g, s.colour.b, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (std::size_t i = 0; i + 2 < s.xyz.size(); i += 3) glVertex3fv(s.xyz.data() + i);
    glEnd();
  }
  glLineWidth(line_width);
  if (lighting) glEnable(GL_LIGHTING);
}

}  // namespace coral::render
