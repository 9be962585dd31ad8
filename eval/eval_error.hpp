#pragma once
// What scoring throws when a trajectory pair cannot be scored (too few associated poses, no overlap in
// time, a ground truth that does not move). what() is one line that says which and why.
#include <stdexcept>
#include <string>

namespace coral::eval {

class EvalError : public std::runtime_error {
 public:
  explicit EvalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace coral::eval
