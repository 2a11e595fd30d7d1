// ParticlesModel's Open config… / Save config as…: the lab's parameters in the
// one particle config format (particles/particle_config.h, docs/reference.md, "Particles"), so a config
// saved in the lab runs with `cglab particles run --config` and one written for that opens here.
#include <string>

#include "core/error.h"
#include "core/output_file.h"
#include "labs/particles/model/particles_model.h"
#include "particles/particle_config.h"

namespace cglab {

particles::ParticleParameters ParticlesModel::config_parameters() const {
  particles::ParticleParameters p = system_->parameters();
  p.k1 = k1_;
  p.count = count_;
  p.obstacles.assign(obstacles_.begin(), obstacles_.begin() + obstacle_count_);
  return p;
}

void ParticlesModel::load_config(const std::string& path) {
  particles::ParticleParameters p = config_parameters();
  particles::SettingOrigins origins;
  particles::read_config(path, p, &origins);
  particles::validate(p, &origins);
  // The lab's own ranges hold for a config's values too: the lab never holds what its sliders and
  // --set refuse. The keys without a lab control (mass_spread, life_min, life_max) keep the
  // config's ranges.
  const auto check = [&](const std::string& key, const std::string& value, int line) {
    if (!controls_.find_parameter(key)) return;
    try {
      controls_.check_set(key + "=" + value);
    } catch (const Error& e) {
      throw InputError(path, line, e.what());
    }
  };
  for (const auto& [key, origin] : origins.by_key)
    if (key != "obstacle") check(key, particles::format_setting(p, key), origin.line);
  if (p.obstacles.size() > static_cast<std::size_t>(kMaxObstacles))
    throw InputError(path, origins.obstacle_lines[kMaxObstacles],
                     "the lab holds at most " + std::to_string(kMaxObstacles) + " obstacles; this is obstacle " +
                         std::to_string(kMaxObstacles + 1));
  for (std::size_t i = 0; i < origins.obstacle_lines.size(); ++i) {
    const particles::Obstacle& o = p.obstacles[i];
    const std::string name = "obstacle" + std::to_string(i);
    check(name + ".center",
          format_number(o.center.x) + "," + format_number(o.center.y) + "," + format_number(o.center.z),
          origins.obstacle_lines[i]);
    check(name + ".radius", format_number(o.radius), origins.obstacle_lines[i]);
  }

  k1_ = p.k1;
  count_ = static_cast<int>(p.count);
  obstacle_count_ = static_cast<int>(p.obstacles.size());
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) obstacles_[i] = p.obstacles[i];
  system_->parameters() = std::move(p);  // k1 and the obstacles as simulated: set by sync_parameters()
  reset();
}

void ParticlesModel::save_config(const std::string& path) const {
  write_output_file(path, particles::format_config(config_parameters()));
}

}  // namespace cglab
