#pragma once
// Where the robot's shanks touched the world: each episode of a shank in contact, with what it touched, when
// and where along the route. The run's share of shank-contact steps says that a terrain was not walked
// cleanly; the episodes say which step of it and which leg, so that a user can see what to change (the
// tread, the rise, the friction) without instrumenting the simulation.
#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace coral::sim {

// One episode: a shank touching, with breaks no longer than ShankContactLog::kMergeGap (a shank resting
// on a nose chatters on and off it from one step to the next; that is one touch, not ten).
struct ShankContact {
  std::string shank;      // the shank's geom, e.g. "HL_shank"
  // The geom it touched first, as world.xml names it ("the world": unnamed): e.g. "seg1_2", a piece of the
  // route's segment 1 (a stair's step is one or more pieces, its top and the slab under it).
  std::string touched;
  std::array<double, 3> point{};  // m, world frame: where it touched first (a nose's corner, say)
  double time = 0.0;              // s, the episode's first step
  double s = 0.0;                 // m, the robot's route arc length then
  double duration = 0.0;          // s, from its first touching step to its last
  long steps = 0;                 // physics steps with this shank touching
};

class ShankContactLog {
 public:
  // s: a break up to this long continues the episode. A twentieth of a trot's 0.2-s swing: a shank that
  // lifts off a nose and lands on it again within it never left the step.
  static constexpr double kMergeGap = 0.01;

  // The robot's shanks: geoms of the bodies under `trunk_body` whose names end in "_shank".
  ShankContactLog(const mjModel* model, int trunk_body);

  bool isShank(int geom) const { return shank_of_geom_[geom] >= 0; }

  // After a step, whose contacts in `data` are of the instant `time` (the step's start): extends the
  // episode of each shank touching that began or touched within kMergeGap, opens one for the others.
  // Returns whether any shank touches.
  bool record(const mjModel* model, const mjData* data, double time, double s);

  // Every episode so far, closed or still open, in the order they began.
  const std::vector<ShankContact>& episodes() const { return episodes_; }

 private:
  std::vector<int> shank_of_geom_;              // per geom: the shank's index, or -1
  std::vector<std::optional<std::size_t>> last_;  // per shank: its latest episode in episodes_
  std::vector<char> touching_;                    // per shank, scratch of record()
  std::vector<ShankContact> episodes_;
};

// The episode with the most touching steps (the first of equals), or none.
std::optional<ShankContact> longestShankContact(const std::vector<ShankContact>& episodes);

// "FL_shank on seg1_2 at (2.10, 0.12, -0.30) from t = 3.162 s for 0.098 s (74 steps), robot at s = 1.56 m".
std::string describe(const ShankContact& contact);

}  // namespace coral::sim
