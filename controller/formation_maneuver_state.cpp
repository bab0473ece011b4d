#include "controller/formation_maneuver_state.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "controller/json_reader.hpp"
#include "planner3d/verification.hpp"

namespace dragfleet::controller {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw OptionsError("formation state: '" + path + "' " + what, path);
}

const json& member(const json& obj, const char* key, const std::string& path) {
  if (!obj.is_object() || !obj.contains(key)) bad(path + "." + key, "is missing");
  return obj.at(key);
}

double number_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_number()) bad(path + "." + key, "must be a number");
  return v.get<double>();
}

int integer_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_number_integer()) bad(path + "." + key, "must be an integer");
  return v.get<int>();
}

std::string string_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_string()) bad(path + "." + key, "must be a string");
  return v.get<std::string>();
}

std::vector<double> numbers_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_array()) bad(path + "." + key, "must be an array of numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_number()) bad(path + "." + key + "[" + std::to_string(k) + "]", "must be a number");
    out.push_back(v[k].get<double>());
  }
  return out;
}

json epoch_json(const astro::Epoch& t) { return json::array({t.tai_whole_seconds(), t.tai_fraction_seconds()}); }

astro::Epoch epoch_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number()) {
    bad(path + "." + key, "must be [TAI whole seconds, fraction]");
  }
  return astro::Epoch::from_tai_parts(v[0].get<std::int64_t>(), v[1].get<double>());
}

/// A matrix as its rows x cols and column-major values.
json matrix_json(const Eigen::MatrixXd& m) {
  json values = json::array();
  for (Eigen::Index k = 0; k < m.size(); ++k) values.push_back(m.data()[k]);
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"values", values}};
}

Eigen::MatrixXd matrix_of(const json& j, const std::string& path) {
  const int rows = integer_at(j, "rows", path), cols = integer_at(j, "cols", path);
  const std::vector<double> v = numbers_at(j, "values", path);
  if (rows < 0 || cols < 0 || static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != v.size()) {
    bad(path + ".values", "has " + std::to_string(v.size()) + " entries for a " + std::to_string(rows) + " x " +
                              std::to_string(cols) + " matrix");
  }
  Eigen::MatrixXd m(rows, cols);
  for (std::size_t k = 0; k < v.size(); ++k) m.data()[k] = v[k];
  return m;
}

json trajectory_json(const planner3d::CollocatedTrajectory& t) {
  json states = json::array(), controls = json::array();
  for (const auto& m : t.interval_states()) states.push_back(matrix_json(m));
  for (const auto& m : t.interval_controls()) controls.push_back(matrix_json(m));
  return {{"breaks", t.mesh().breaks},
          {"points", t.mesh().points},
          {"final_time_s", t.final_time()},
          {"states", states},
          {"controls", controls}};
}

planner3d::CollocatedTrajectory trajectory_of(const json& j, const std::string& path) {
  planner3d::Mesh mesh;
  mesh.breaks = numbers_at(j, "breaks", path);
  const json& pts = member(j, "points", path);
  if (!pts.is_array()) bad(path + ".points", "must be an array of integers");
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!pts[k].is_number_integer()) bad(path + ".points[" + std::to_string(k) + "]", "must be an integer");
    mesh.points.push_back(pts[k].get<int>());
  }
  const double tf = number_at(j, "final_time_s", path);
  std::vector<Eigen::MatrixXd> states, controls;
  const json& s = member(j, "states", path);
  const json& c = member(j, "controls", path);
  if (!s.is_array() || !c.is_array()) bad(path, "states and controls must be arrays");
  for (std::size_t k = 0; k < s.size(); ++k) states.push_back(matrix_of(s[k], path + ".states[" + std::to_string(k) + "]"));
  for (std::size_t k = 0; k < c.size(); ++k) {
    controls.push_back(matrix_of(c[k], path + ".controls[" + std::to_string(k) + "]"));
  }
  return planner3d::CollocatedTrajectory(std::move(mesh), tf, std::move(states), std::move(controls));
}

json model_json(const planner3d::TraubModel& m) {
  return {{"density", {{"A_kg_m3", m.density.A_kg_m3}, {"B", m.density.B}, {"C_rad", m.density.C_rad},
                       {"D_m", m.density.D_m}}},
          {"chief_inverse_beta_cos", m.chief_aero.inverse_beta_cos},
          {"chief_inverse_beta_lift_sin", m.chief_aero.inverse_beta_lift_sin},
          {"deputy_inverse_beta_cos", m.deputy_aero.inverse_beta_cos},
          {"deputy_inverse_beta_lift_sin", m.deputy_aero.inverse_beta_lift_sin},
          {"chief_inertia_z_kg_m2", m.chief_inertia_z_kg_m2},
          {"deputy_inertia_z_kg_m2", m.deputy_inertia_z_kg_m2}};
}

planner3d::TraubModel model_of(const json& j, const std::string& path) {
  planner3d::TraubModel m;
  const json& d = member(j, "density", path);
  m.density.A_kg_m3 = number_at(d, "A_kg_m3", path + ".density");
  m.density.B = number_at(d, "B", path + ".density");
  m.density.C_rad = number_at(d, "C_rad", path + ".density");
  m.density.D_m = number_at(d, "D_m", path + ".density");
  m.chief_aero.inverse_beta_cos = numbers_at(j, "chief_inverse_beta_cos", path);
  m.chief_aero.inverse_beta_lift_sin = numbers_at(j, "chief_inverse_beta_lift_sin", path);
  m.deputy_aero.inverse_beta_cos = numbers_at(j, "deputy_inverse_beta_cos", path);
  m.deputy_aero.inverse_beta_lift_sin = numbers_at(j, "deputy_inverse_beta_lift_sin", path);
  m.chief_inertia_z_kg_m2 = number_at(j, "chief_inertia_z_kg_m2", path);
  m.deputy_inertia_z_kg_m2 = number_at(j, "deputy_inertia_z_kg_m2", path);
  return m;
}

}  // namespace

json formation_state_to_json(const FormationManeuverState& s) {
  return {{"request_json", s.request_json},
          {"final_epoch", epoch_json(s.final_epoch)},
          {"initial_plan_chief_decay_m", s.initial_plan_chief_decay_m},
          {"plan",
           {{"start", epoch_json(s.plan.start)},
            {"revision", s.plan.revision},
            {"chief_decay_m", s.plan.chief_decay_m},
            {"model", model_json(s.plan.model)},
            {"trajectory", trajectory_json(s.plan.trajectory)}}},
          {"replans", s.replans},
          {"failed_replans", s.failed_replans},
          {"last_status", s.last_status},
          {"last_message", s.last_message}};
}

FormationManeuverState formation_state_from_json(const json& doc) {
  const std::string root = "formation_state";
  if (!doc.is_object()) bad(root, "must be an object");
  FormationManeuverState s;
  s.request_json = string_at(doc, "request_json", root);
  s.final_epoch = epoch_at(doc, "final_epoch", root);
  s.initial_plan_chief_decay_m = number_at(doc, "initial_plan_chief_decay_m", root);
  const json& p = member(doc, "plan", root);
  const std::string pp = root + ".plan";
  s.plan.start = epoch_at(p, "start", pp);
  s.plan.revision = integer_at(p, "revision", pp);
  s.plan.chief_decay_m = number_at(p, "chief_decay_m", pp);
  s.plan.model = model_of(member(p, "model", pp), pp + ".model");
  s.plan.trajectory = trajectory_of(member(p, "trajectory", pp), pp + ".trajectory");
  s.replans = integer_at(doc, "replans", root);
  s.failed_replans = integer_at(doc, "failed_replans", root);
  s.last_status = string_at(doc, "last_status", root);
  s.last_message = string_at(doc, "last_message", root);
  return s;
}

std::shared_ptr<const astro::AttitudeLaw> yaw_attitude_law(const FormationPlanInForce& plan, int state_index) {
  return std::make_shared<planner3d::YawProfileAttitude>(plan.trajectory, state_index, plan.start);
}

}  // namespace dragfleet::controller
