#include "sim/io/config_io.hpp"

namespace relayfleet::sim::io {

const std::vector<SimNumberKey>& sim_number_keys() {
  static const std::vector<SimNumberKey> kKeys = {
      {"dt", &SimConfig::dt, {1e-4, 10.0, "s"}, "time step (s)"},
      {"robot_radius", &SimConfig::robot_radius, {1e-3, 100.0, "m"}, "robot radius (m)"},
      {"arrival_tolerance", &SimConfig::arrival_tolerance, {1e-6, 100.0, "m"},
       "a travel ends this close to its waypoint (m)"},
      {"service_tolerance", &SimConfig::service_tolerance, {1e-6, 1000.0, "m"},
       "a service must happen this close to its place (m)"},
      {"max_acceleration", &SimConfig::max_acceleration, {0.0, 1e6, "m/s^2"},
       "acceleration limit (m/s^2), 0 = unlimited"},
      {"service_radius", &SimConfig::service_radius, {1e-6, 1000.0, "m"},
       "with collisions: close enough to serve when blocked (m)"},
      {"trajectory_rate", &SimConfig::trajectory_rate, {1e-3, 1000.0, "Hz"},
       "pose samples per second in the log (Hz)"},
      {"time_limit_factor", &SimConfig::time_limit_factor, {1.0, 1e6, ""},
       "stop after this factor x the planned makespan + 600 s"},
  };
  return kKeys;
}

std::vector<std::string> sim_config_keys() {
  std::vector<std::string> keys;
  for (const SimNumberKey& k : sim_number_keys()) keys.emplace_back(k.key);
  keys.emplace_back("collisions");
  keys.emplace_back("fixed_steps");
  return keys;
}

SimConfig sim_config_from(const relayfleet::io::Fields& f) {
  SimConfig c;
  for (const SimNumberKey& k : sim_number_keys()) f.read(k.key, &(c.*k.member), k.range);
  f.read("collisions", &c.collisions);
  f.read("fixed_steps", &c.fixed_steps);
  return c;
}

SimConfig logged_sim_config_from(const relayfleet::io::Fields& f) {
  SimConfig c;
  for (const SimNumberKey& k : sim_number_keys()) c.*k.member = f.number(k.key, k.range);
  c.collisions = f.boolean("collisions");
  f.read("fixed_steps", &c.fixed_steps);  // written only when on
  return c;
}

CheckTolerances check_tolerances_from(const relayfleet::io::Fields& f) {
  CheckTolerances t;
  if (f.read("tol_distance", &t.fleet_distance, {0.0, 10.0, "relative"})) {
    t.robot_distance = t.fleet_distance;
  }
  double makespan = 0.0;
  if (f.read("tol_makespan", &makespan, {0.0, 10.0, "relative"})) t.makespan = makespan;
  return t;
}

std::vector<std::string> check_keys() { return {"tol_distance", "tol_makespan"}; }

}  // namespace relayfleet::sim::io
