#pragma once
// One CSV field as RFC 4180 writes it: quoted (with quotes doubled) only when it holds a separator, a
// quote or a line break, so file paths and names with commas survive.
#include <string>

namespace coral::eval {

inline void appendCsvField(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

}  // namespace coral::eval
