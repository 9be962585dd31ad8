#include "sim/shank_contact_log.hpp"

#include <cstdio>
#include <string_view>

namespace coral::sim {

ShankContactLog::ShankContactLog(const mjModel* model, int trunk_body) : shank_of_geom_(model->ngeom, -1) {
  int shanks = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->body_rootid[model->geom_bodyid[g]] != trunk_body) continue;  // not part of the robot
    const char* name = mj_id2name(model, mjOBJ_GEOM, g);
    if (std::string_view(name ? name : "").ends_with("_shank")) shank_of_geom_[g] = shanks++;
  }
  last_.resize(shanks);
  touching_.resize(shanks);
}

bool ShankContactLog::record(const mjModel* model, const mjData* data, double time, double s) {
  touching_.assign(touching_.size(), 0);
  bool any = false;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    const int geom = isShank(c.geom1) ? c.geom1 : isShank(c.geom2) ? c.geom2 : -1;
    if (geom < 0) continue;
    any = true;
    const int k = shank_of_geom_[geom];
    if (touching_[k]) continue;  // one count a step, whatever the number of contact points
    touching_[k] = 1;
    if (last_[k]) {
      ShankContact& episode = episodes_[*last_[k]];
      if (time - (episode.time + episode.duration) <= kMergeGap + 1e-9) {
        episode.duration = time - episode.time;
        ++episode.steps;
        continue;
      }
    }
    const char* shank = mj_id2name(model, mjOBJ_GEOM, geom);
    const char* other = mj_id2name(model, mjOBJ_GEOM, geom == c.geom1 ? c.geom2 : c.geom1);
    last_[k] = episodes_.size();
    episodes_.push_back(
        {shank ? shank : "shank", other ? other : "the world", {c.pos[0], c.pos[1], c.pos[2]}, time, s, 0.0, 1});
  }
  return any;
}

std::optional<ShankContact> longestShankContact(const std::vector<ShankContact>& episodes) {
  std::optional<ShankContact> longest;
  for (const ShankContact& e : episodes)
    if (!longest || e.steps > longest->steps) longest = e;
  return longest;
}

std::string describe(const ShankContact& contact) {
  char text[240];
  const std::array<double, 3>& p = contact.point;
  std::snprintf(text, sizeof(text),
                "%s on %s at (%.2f, %.2f, %.2f) from t = %.3f s for %.3f s (%ld steps), robot at s = %.2f m",
                contact.shank.c_str(), contact.touched.c_str(), p[0], p[1], p[2], contact.time, contact.duration,
                contact.steps, contact.s);
  return text;
}

}  // namespace coral::sim
