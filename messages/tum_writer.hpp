#pragma once
// Writes a trajectory in the TUM format that readTum (dataset.hpp) reads back: one pose a line,
// `t tx ty tz qx qy qz qw`, numbers in shortest round-trip form, so a round trip is bit-exact.
#include <string>
#include <vector>

#include "messages/messages.hpp"

namespace coral::msg {

// Writes `poses` to `path` (replaced if it exists) with a '#' header line. Refuses, with a DatasetError
// naming the file and nothing written, what readTum would reject: non-finite numbers, time not strictly
// increasing, quaternions that are not unit (within 1e-3). I/O failures are DatasetErrors too.
void writeTum(const std::string& path, const std::vector<PoseStamped>& poses);

}  // namespace coral::msg
