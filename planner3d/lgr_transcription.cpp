#include "planner3d/lgr_transcription.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "astro/core/errors.hpp"
#include "planner3d/bernstein_enclosure.hpp"
#include "planner3d/lgr.hpp"

namespace dragfleet::planner3d {

namespace {

void require_size(const char* what, Eigen::Index got, Eigen::Index want) {
  if (got != want) {
    throw InvalidArgument(std::string("LgrTranscription: ") + what + " has " + std::to_string(got) +
                          " entries, the problem needs " + std::to_string(want));
  }
}

/// The enclosure rows are bounded this fraction of the bound's half range (of its magnitude for a one-sided bound)
/// inside the bound: Ipopt relaxes every bound by bound_relax_factor (1e-8 relative) and accepts constraint
/// violations up to constr_viol_tol (1e-8 absolute on these rows, whose scaled values are O(1)), and the delivered
/// polynomial must satisfy the bound itself, not the relaxed one. The node values need no margin: Ipopt projects the
/// variables back into their original bounds (honor_original_bounds).
constexpr double kEnclosureMargin = 1e-7;

bool same_point(const std::vector<double>& cache, const double* z, int n) {
  return static_cast<int>(cache.size()) == n && std::memcmp(cache.data(), z, sizeof(double) * n) == 0;
}

}  // namespace

LgrTranscription::LgrTranscription(const OptimalControlProblem& problem, Mesh mesh)
    : problem_(problem), mesh_(std::move(mesh)) {
  mesh_.validate();
  nx_ = problem_.state_dim();
  nu_ = problem_.control_dim();
  ne_ = problem_.event_dim();
  if (nx_ < 1 || nu_ < 0 || ne_ < 0) throw InvalidArgument("LgrTranscription: problem dimensions must be positive");
  bounds_ = problem_.bounds();
  scaling_ = problem_.scaling();
  require_size("x_lower", bounds_.x_lower.size(), nx_);
  require_size("x_upper", bounds_.x_upper.size(), nx_);
  require_size("u_lower", bounds_.u_lower.size(), nu_);
  require_size("u_upper", bounds_.u_upper.size(), nu_);
  require_size("x0_lower", bounds_.x0_lower.size(), nx_);
  require_size("x0_upper", bounds_.x0_upper.size(), nx_);
  require_size("xf_lower", bounds_.xf_lower.size(), nx_);
  require_size("xf_upper", bounds_.xf_upper.size(), nx_);
  require_size("x_offset", scaling_.x_offset.size(), nx_);
  require_size("x_scale", scaling_.x_scale.size(), nx_);
  require_size("u_scale", scaling_.u_scale.size(), nu_);
  require_size("event_scale", scaling_.event_scale.size(), ne_);
  if (!(scaling_.x_scale.array() > 0.0).all() || !(scaling_.u_scale.array() > 0.0).all() ||
      !(scaling_.event_scale.array() > 0.0).all() || !(scaling_.tf_scale > 0.0) || !(scaling_.objective_scale > 0.0)) {
    throw InvalidArgument("LgrTranscription: every scale factor must be > 0");
  }
  if (!(bounds_.tf_lower > 0.0) || !(bounds_.tf_upper >= bounds_.tf_lower)) {
    throw InvalidArgument("LgrTranscription: final-time bounds must satisfy 0 < tf_lower <= tf_upper, got [" +
                          std::to_string(bounds_.tf_lower) + ", " + std::to_string(bounds_.tf_upper) + "]");
  }
  problem_.event_bounds(event_lower_, event_upper_);
  require_size("event lower bounds", event_lower_.size(), ne_);
  require_size("event upper bounds", event_upper_.size(), ne_);

  control_scale_full_.resize(nx_ + nu_);
  control_scale_full_ << scaling_.x_scale, scaling_.u_scale;

  f_sparsity_ = problem_.dynamics_sparsity();
  if (f_sparsity_.rows() != nx_ || f_sparsity_.cols() != nx_ + nu_) {
    throw InvalidArgument("LgrTranscription: dynamics sparsity must be nx x (nx + nu)");
  }
  f_hess_sparsity_ = problem_.dynamics_hessian_sparsity();
  if (f_hess_sparsity_.rows() != nx_ + nu_ || f_hess_sparsity_.cols() != nx_ + nu_) {
    throw InvalidArgument("LgrTranscription: dynamics Hessian sparsity must be (nx + nu) square");
  }
  e_sparsity_ = problem_.events_sparsity();
  if (e_sparsity_.rows() != ne_ || e_sparsity_.cols() != 2 * nx_ + 1) {
    throw InvalidArgument("LgrTranscription: event sparsity must be ne x (2 nx + 1)");
  }
  b_hess_sparsity_ = problem_.boundary_hessian_sparsity();
  if (b_hess_sparsity_.rows() != 2 * nx_ + 1 || b_hess_sparsity_.cols() != 2 * nx_ + 1) {
    throw InvalidArgument("LgrTranscription: boundary Hessian sparsity must be (2 nx + 1) square");
  }

  n_coll_ = mesh_.collocation_points();
  n_points_ = n_coll_ + 1;
  n_vars_ = n_coll_ * (nx_ + nu_) + nx_ + 1;
  intervals_.resize(mesh_.intervals());
  interval_of_point_.resize(n_coll_);
  int first = 0;
  for (int k = 0; k < mesh_.intervals(); ++k) {
    IntervalInfo& info = intervals_[k];
    info.n = mesh_.points[k];
    info.first = first;
    info.ds = mesh_.breaks[k + 1] - mesh_.breaks[k];
    info.d = &lgr_table(info.n).differentiation;
    for (int i = 0; i < info.n; ++i) interval_of_point_[first + i] = k;
    first += info.n;
  }
  build_enclosures();
  n_cons_ = n_coll_ * nx_ + ne_ + n_enclosure_;
  f_values_.setZero(nx_, n_coll_);
  jacobians_.assign(n_coll_, Eigen::MatrixXd::Zero(nx_, nx_ + nu_));
  build_structures();
  set_guess_from_problem();
}

void LgrTranscription::build_enclosures() {
  enclosures_.clear();
  n_enclosure_ = 0;
  // collocated_only: the polynomial through the values at the N collocation points only (the time derivative of a
  // kinematic partner's state polynomial, rate_state_of); controls always have that support.
  auto add = [&](bool control, int index, PathBoundEnforcement mode, bool collocated_only) {
    if (mode == PathBoundEnforcement::kNodes) return;
    const double lo = control ? bounds_.u_lower(index) : bounds_.x_lower(index);
    const double hi = control ? bounds_.u_upper(index) : bounds_.x_upper(index);
    if (!std::isfinite(lo) && !std::isfinite(hi)) return;
    const double margin = kEnclosureMargin * (std::isfinite(lo) && std::isfinite(hi)
                                                  ? 0.5 * (hi - lo)
                                                  : std::max(1.0, std::abs(std::isfinite(lo) ? lo : hi)));
    const double scale = control ? scaling_.u_scale(index) : scaling_.x_scale(index);
    const double offset = control ? 0.0 : scaling_.x_offset(index);
    const double inf = std::numeric_limits<double>::infinity();
    for (const IntervalInfo& iv : intervals_) {
      const LgrTable& t = lgr_table(iv.n);
      // The polynomial's own support (state: LGR points and +1; control: LGR points) and the pieces it is bounded on.
      const Eigen::VectorXd& support = control || collocated_only ? t.points : t.state_support;
      std::vector<std::pair<double, double>> pieces;
      if (mode == PathBoundEnforcement::kInterval) {
        pieces.emplace_back(-1.0, 1.0);
      } else {
        for (int g = 0; g < iv.n; ++g) pieces.emplace_back(t.state_support(g), t.state_support(g + 1));
      }
      auto is_node = [&](double tau) { return (support.array() == tau).any(); };
      std::vector<Eigen::RowVectorXd> rows;
      for (const auto& [a, b] : pieces) {
        const Eigen::MatrixXd m = bernstein_coefficient_matrix(support, a, b);
        // c_0 = p(a) and c_n = p(b): node values (already variable-bounded) when a, b are support points.
        const Eigen::Index k0 = is_node(a) ? 1 : 0;
        const Eigen::Index k1 = is_node(b) ? m.rows() - 1 : m.rows();
        for (Eigen::Index k = k0; k < k1; ++k) rows.push_back(m.row(k));
      }
      if (rows.empty()) continue;
      EnclosureBlock blk;
      blk.first = iv.first;
      blk.control = control;
      blk.index = index;
      blk.rows.resize(static_cast<Eigen::Index>(rows.size()), support.size());
      for (std::size_t k = 0; k < rows.size(); ++k) blk.rows.row(static_cast<Eigen::Index>(k)) = rows[k];
      blk.lower = std::isfinite(lo) ? (lo + margin - offset) / scale : -inf;
      blk.upper = std::isfinite(hi) ? (hi - margin - offset) / scale : inf;
      n_enclosure_ += static_cast<int>(blk.rows.rows());
      enclosures_.push_back(std::move(blk));
    }
  };
  for (int r = 0; r < nx_; ++r) add(false, r, problem_.state_bound_enforcement(r), false);
  for (int q = 0; q < nu_; ++q) add(true, q, problem_.control_bound_enforcement(q), true);
  for (int r = 0; r < nx_; ++r) {
    const int s = problem_.rate_state_of(r);
    if (s < 0) continue;
    if (s >= nx_) throw InvalidArgument("LgrTranscription: rate_state_of(" + std::to_string(r) + ") out of range");
    add(false, s, problem_.state_bound_enforcement(s), true);
  }
}

void LgrTranscription::build_structures() {
  jac_structure_ = SparsityPattern{};
  fill_jacobian(nullptr, true);
  hess_structure_ = SparsityPattern{};
  if (problem_.has_dynamics_hessian()) fill_hessian(nullptr, 0.0, nullptr, nullptr, true);
}

int LgrTranscription::boundary_variable(int b) const {
  if (b < nx_) return state_variable(0) + b;
  if (b < 2 * nx_) return state_variable(n_points_ - 1) + (b - nx_);
  return final_time_variable();
}

void LgrTranscription::unscale_point(const double* z, int point, bool with_control, Eigen::VectorXd& x,
                                     Eigen::VectorXd& u) const {
  const int base = state_variable(point);
  x = scaling_.x_offset + scaling_.x_scale.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(z + base, nx_));
  if (with_control) {
    u = scaling_.u_scale.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(z + base + nx_, nu_));
  }
}

void LgrTranscription::boundary_arguments(const double* z, Eigen::VectorXd& x0, Eigen::VectorXd& xf, double& tf) const {
  Eigen::VectorXd dummy;
  unscale_point(z, 0, false, x0, dummy);
  unscale_point(z, n_points_ - 1, false, xf, dummy);
  tf = scaling_.tf_scale * z[final_time_variable()];
}

namespace {
/// Normalised time of local tau in interval k.
double mesh_time(const Mesh& mesh, int k, double tau) {
  return mesh.breaks[k] + (mesh.breaks[k + 1] - mesh.breaks[k]) * (tau + 1.0) / 2.0;
}
}  // namespace

void LgrTranscription::set_guess_from_problem() {
  z0_.resize(n_vars_);
  const double tf = problem_.guess_final_time();
  Eigen::VectorXd x(nx_), u(nu_);
  int p = 0;
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const LgrTable& t = lgr_table(mesh_.points[k]);
    for (int i = 0; i < t.n; ++i, ++p) {
      problem_.guess(mesh_time(mesh_, k, t.points(i)), x, u);
      const int base = state_variable(p);
      z0_.segment(base, nx_) = (x - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
      z0_.segment(base + nx_, nu_) = u.cwiseQuotient(scaling_.u_scale);
    }
  }
  problem_.guess(1.0, x, u);
  z0_.segment(state_variable(p), nx_) = (x - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
  z0_(final_time_variable()) = tf / scaling_.tf_scale;
}

void LgrTranscription::set_guess(const CollocatedTrajectory& previous) {
  if (previous.state_dim() != nx_ || previous.control_dim() != nu_) {
    throw InvalidArgument("LgrTranscription::set_guess: trajectory dimensions do not match the problem");
  }
  z0_.resize(n_vars_);
  const double tf = previous.final_time();
  int p = 0;
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const LgrTable& t = lgr_table(mesh_.points[k]);
    for (int i = 0; i < t.n; ++i, ++p) {
      const double time = tf * mesh_time(mesh_, k, t.points(i));
      const Eigen::VectorXd x = previous.state(time);
      const Eigen::VectorXd u = previous.control(time);
      const int base = state_variable(p);
      z0_.segment(base, nx_) = (x - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
      z0_.segment(base + nx_, nu_) = u.cwiseQuotient(scaling_.u_scale);
    }
  }
  z0_.segment(state_variable(p), nx_) = (previous.state(tf) - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
  z0_(final_time_variable()) = tf / scaling_.tf_scale;
}

void LgrTranscription::set_initial_point(const Eigen::VectorXd& z) {
  require_size("initial point", z.size(), n_vars_);
  z0_ = z;
}

void LgrTranscription::collocation_point_info(int c, double& s, double& weight, double& ds) const {
  const IntervalInfo& iv = intervals_[interval_of_point_[c]];
  const LgrTable& t = lgr_table(iv.n);
  const int i = c - iv.first;
  const int k = interval_of_point_[c];
  s = mesh_time(mesh_, k, t.points(i));
  weight = t.weights(i);
  ds = iv.ds;
}

namespace {
/// Piecewise-linear interpolation of samples (ascending times, one column per time), constant beyond the ends.
Eigen::VectorXd interpolate_columns(const std::vector<double>& times, const Eigen::MatrixXd& values, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return values.col(0);
  if (it == times.end()) return values.col(values.cols() - 1);
  const std::size_t j = static_cast<std::size_t>(it - times.begin());
  const double w = (t - times[j - 1]) / (times[j] - times[j - 1]);
  return (1.0 - w) * values.col(static_cast<Eigen::Index>(j - 1)) + w * values.col(static_cast<Eigen::Index>(j));
}
}  // namespace

void LgrTranscription::map_multipliers(const LgrTranscription& from, const Eigen::VectorXd& lambda,
                                       const Eigen::VectorXd& z_lower, const Eigen::VectorXd& z_upper,
                                       Eigen::VectorXd& lambda_out, Eigen::VectorXd& z_lower_out,
                                       Eigen::VectorXd& z_upper_out) const {
  if (from.nx_ != nx_ || from.nu_ != nu_ || from.ne_ != ne_) {
    throw InvalidArgument("LgrTranscription::map_multipliers: the other transcription has another problem size");
  }
  require_size("multipliers", lambda.size(), from.n_cons_);
  require_size("lower-bound multipliers", z_lower.size(), from.n_vars_);
  require_size("upper-bound multipliers", z_upper.size(), from.n_vars_);
  const int nxu = nx_ + nu_;
  // Net bound force on every old variable: z_U - z_L plus what the enclosure rows exert (J_rows^T lambda_rows).
  // Fixed variables (the initial state) carry the boundary condition's force, not a path bound's: left out, so that
  // the interpolation does not spread it onto the free neighbours.
  Eigen::VectorXd force = z_upper - z_lower;
  {
    Eigen::VectorXd lo, hi;
    from.variable_bounds(lo, hi);
    for (int v = 0; v < from.n_vars_; ++v) {
      if (lo(v) == hi(v)) force(v) = 0.0;
    }
  }
  int row = from.n_coll_ * nx_ + ne_;
  for (const EnclosureBlock& b : from.enclosures_) {
    for (Eigen::Index i = 0; i < b.rows.rows(); ++i, ++row) {
      for (Eigen::Index j = 0; j < b.rows.cols(); ++j) {
        force(from.enclosure_variable(b, static_cast<int>(j))) += lambda(row) * b.rows(i, j);
      }
    }
  }
  // Samples at the old collocation points: costate (nx) and force density (nx + nu).
  std::vector<double> times(static_cast<std::size_t>(from.n_coll_));
  Eigen::MatrixXd costate(nx_, from.n_coll_), density(nxu, from.n_coll_);
  for (int c = 0; c < from.n_coll_; ++c) {
    double s, w, ds;
    from.collocation_point_info(c, s, w, ds);
    times[static_cast<std::size_t>(c)] = s;
    costate.col(c) = lambda.segment(c * nx_, nx_) / w;
    density.col(c) = force.segment(from.state_variable(c), nxu) / (0.5 * w * ds);
  }
  lambda_out.setZero(n_cons_);
  Eigen::VectorXd f_new = Eigen::VectorXd::Zero(n_vars_);
  for (int c = 0; c < n_coll_; ++c) {
    double s, w, ds;
    collocation_point_info(c, s, w, ds);
    lambda_out.segment(c * nx_, nx_) = w * interpolate_columns(times, costate, s);
    f_new.segment(state_variable(c), nxu) = (0.5 * w * ds) * interpolate_columns(times, density, s);
  }
  lambda_out.segment(n_coll_ * nx_, ne_) = lambda.segment(from.n_coll_ * nx_, ne_);
  // The final point (not collocated) and t_f keep their multipliers.
  f_new.segment(state_variable(n_points_ - 1), nx_) = force.segment(from.state_variable(from.n_points_ - 1), nx_);
  f_new(final_time_variable()) = force(from.final_time_variable());
  z_upper_out = f_new.cwiseMax(0.0);
  z_lower_out = (-f_new).cwiseMax(0.0);
}

void LgrTranscription::variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(n_vars_);
  upper.resize(n_vars_);
  auto scaled = [&](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int base) {
    lower.segment(base, nx_) = (lo - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
    upper.segment(base, nx_) = (hi - scaling_.x_offset).cwiseQuotient(scaling_.x_scale);
  };
  for (int p = 0; p < n_points_; ++p) {
    Eigen::VectorXd lo = bounds_.x_lower, hi = bounds_.x_upper;
    if (p == 0) {
      lo = lo.cwiseMax(bounds_.x0_lower);
      hi = hi.cwiseMin(bounds_.x0_upper);
    }
    if (p == n_points_ - 1) {
      lo = lo.cwiseMax(bounds_.xf_lower);
      hi = hi.cwiseMin(bounds_.xf_upper);
    }
    scaled(lo, hi, state_variable(p));
    if (p < n_coll_) {
      lower.segment(control_variable(p), nu_) = bounds_.u_lower.cwiseQuotient(scaling_.u_scale);
      upper.segment(control_variable(p), nu_) = bounds_.u_upper.cwiseQuotient(scaling_.u_scale);
    }
  }
  lower(final_time_variable()) = bounds_.tf_lower / scaling_.tf_scale;
  upper(final_time_variable()) = bounds_.tf_upper / scaling_.tf_scale;
}

void LgrTranscription::constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.setZero(n_cons_);
  upper.setZero(n_cons_);
  for (int e = 0; e < ne_; ++e) {
    lower(n_coll_ * nx_ + e) = event_lower_(e) / scaling_.event_scale(e);
    upper(n_coll_ * nx_ + e) = event_upper_(e) / scaling_.event_scale(e);
  }
  int row = n_coll_ * nx_ + ne_;
  for (const EnclosureBlock& b : enclosures_) {
    for (Eigen::Index k = 0; k < b.rows.rows(); ++k, ++row) {
      lower(row) = b.lower;
      upper(row) = b.upper;
    }
  }
}

double LgrTranscription::objective(const double* z) {
  Eigen::VectorXd x0, xf;
  double tf;
  boundary_arguments(z, x0, xf, tf);
  return problem_.objective(x0, xf, tf) / scaling_.objective_scale;
}

void LgrTranscription::objective_gradient(const double* z, double* gradient) {
  Eigen::VectorXd x0, xf;
  double tf;
  boundary_arguments(z, x0, xf, tf);
  Eigen::VectorXd g;
  problem_.objective_gradient(x0, xf, tf, g);
  require_size("objective gradient", g.size(), 2 * nx_ + 1);
  std::fill(gradient, gradient + n_vars_, 0.0);
  for (int b = 0; b < 2 * nx_ + 1; ++b) {
    const double sc = b < 2 * nx_ ? scaling_.x_scale(b % nx_) : scaling_.tf_scale;
    gradient[boundary_variable(b)] += g(b) * sc / scaling_.objective_scale;
  }
}

void LgrTranscription::evaluate_dynamics(const double* z, bool with_jacobian) {
  // f_values_ always belongs to cache_x_f_; jacobians_ to cache_x_j_, which is cleared whenever f_values_ moves
  // to another point (so a cached Jacobian always comes with the matching f).
  if (with_jacobian ? same_point(cache_x_j_, z, n_vars_) : same_point(cache_x_f_, z, n_vars_)) return;
  Eigen::VectorXd x(nx_), u(nu_), f(nx_);
  for (int c = 0; c < n_coll_; ++c) {
    unscale_point(z, c, true, x, u);
    if (with_jacobian) {
      problem_.dynamics_jacobian(x, u, f, jacobians_[c]);
      if (jacobians_[c].rows() != nx_ || jacobians_[c].cols() != nx_ + nu_) {
        throw InvalidArgument("LgrTranscription: dynamics Jacobian must be nx x (nx + nu)");
      }
    } else {
      problem_.dynamics(x, u, f);
    }
    if (f.size() != nx_) throw InvalidArgument("LgrTranscription: dynamics returned the wrong size");
    f_values_.col(c) = f;
  }
  cache_x_f_.assign(z, z + n_vars_);
  if (with_jacobian) {
    cache_x_j_.assign(z, z + n_vars_);
  } else {
    cache_x_j_.clear();
  }
}

void LgrTranscription::constraints(const double* z, double* g) {
  evaluate_dynamics(z, false);
  const double tf = scaling_.tf_scale * z[final_time_variable()];
  for (const IntervalInfo& iv : intervals_) {
    const double h = tf * iv.ds / 2.0;
    for (int i = 0; i < iv.n; ++i) {
      const int c = iv.first + i;
      for (int r = 0; r < nx_; ++r) {
        double acc = 0.0;
        for (int j = 0; j <= iv.n; ++j) acc += (*iv.d)(i, j) * z[state_variable(iv.first + j) + r];
        g[c * nx_ + r] = acc - h * f_values_(r, c) / scaling_.x_scale(r);
      }
    }
  }
  if (ne_ > 0) {
    Eigen::VectorXd x0, xf, e;
    double tff;
    boundary_arguments(z, x0, xf, tff);
    problem_.events(x0, xf, tff, e);
    require_size("events", e.size(), ne_);
    for (int k = 0; k < ne_; ++k) g[n_coll_ * nx_ + k] = e(k) / scaling_.event_scale(k);
  }
  int row = n_coll_ * nx_ + ne_;
  for (const EnclosureBlock& b : enclosures_) {
    for (Eigen::Index k = 0; k < b.rows.rows(); ++k, ++row) {
      double acc = 0.0;
      for (Eigen::Index j = 0; j < b.rows.cols(); ++j)
        acc += b.rows(k, j) * z[enclosure_variable(b, static_cast<int>(j))];
      g[row] = acc;
    }
  }
}

void LgrTranscription::jacobian_values(const double* z, double* values) {
  evaluate_dynamics(z, true);  // leaves z in cache_x_j_, which fill_jacobian reads
  fill_jacobian(values, false);
}

void LgrTranscription::fill_jacobian(double* values, bool structure_only) {
  std::size_t k = 0;
  const double* z = structure_only ? nullptr : cache_x_j_.data();
  const double tf = structure_only ? 0.0 : scaling_.tf_scale * z[final_time_variable()];
  auto put = [&](int row, int col, double v) {
    if (structure_only) {
      jac_structure_.add(row, col);
    } else {
      values[k] = v;
    }
    ++k;
  };
  for (const IntervalInfo& iv : intervals_) {
    const double h = tf * iv.ds / 2.0;
    const double dh_dw = scaling_.tf_scale * iv.ds / 2.0;
    for (int i = 0; i < iv.n; ++i) {
      const int c = iv.first + i;
      const Eigen::MatrixXd* jac = structure_only ? nullptr : &jacobians_[c];
      for (int r = 0; r < nx_; ++r) {
        const int row = c * nx_ + r;
        const double inv_s = 1.0 / scaling_.x_scale(r);
        for (int j = 0; j <= iv.n; ++j) {
          if (j == i) continue;
          put(row, state_variable(iv.first + j) + r, structure_only ? 0.0 : (*iv.d)(i, j));
        }
        for (int q = 0; q < nx_; ++q) {
          if (q != r && !f_sparsity_(r, q)) continue;
          double v = 0.0;
          if (!structure_only) {
            v = (q == r ? (*iv.d)(i, i) : 0.0) - h * (*jac)(r, q) * scaling_.x_scale(q) * inv_s;
          }
          put(row, state_variable(c) + q, v);
        }
        for (int q = 0; q < nu_; ++q) {
          if (!f_sparsity_(r, nx_ + q)) continue;
          put(row, control_variable(c) + q,
              structure_only ? 0.0 : -h * (*jac)(r, nx_ + q) * scaling_.u_scale(q) * inv_s);
        }
        put(row, final_time_variable(), structure_only ? 0.0 : -dh_dw * f_values_(r, c) * inv_s);
      }
    }
  }
  if (ne_ > 0) {
    Eigen::MatrixXd ej;
    if (!structure_only) {
      Eigen::VectorXd x0, xf;
      double tff;
      boundary_arguments(z, x0, xf, tff);
      problem_.events_jacobian(x0, xf, tff, ej);
      if (ej.rows() != ne_ || ej.cols() != 2 * nx_ + 1) {
        throw InvalidArgument("LgrTranscription: event Jacobian must be ne x (2 nx + 1)");
      }
    }
    for (int e = 0; e < ne_; ++e) {
      for (int b = 0; b < 2 * nx_ + 1; ++b) {
        if (!e_sparsity_(e, b)) continue;
        const double sc = b < 2 * nx_ ? scaling_.x_scale(b % nx_) : scaling_.tf_scale;
        put(n_coll_ * nx_ + e, boundary_variable(b), structure_only ? 0.0 : ej(e, b) * sc / scaling_.event_scale(e));
      }
    }
  }
  int row = n_coll_ * nx_ + ne_;
  for (const EnclosureBlock& b : enclosures_) {
    for (Eigen::Index i = 0; i < b.rows.rows(); ++i, ++row) {
      for (Eigen::Index j = 0; j < b.rows.cols(); ++j)
        put(row, enclosure_variable(b, static_cast<int>(j)), b.rows(i, j));
    }
  }
}

void LgrTranscription::hessian_values(const double* z, double sigma, const double* lambda, double* values) {
  fill_hessian(z, sigma, lambda, values, false);
}

void LgrTranscription::fill_hessian(const double* z, double sigma, const double* lambda, double* values,
                                    bool structure_only) {
  std::size_t k = 0;
  auto put = [&](int row, int col, double v) {
    if (structure_only) {
      hess_structure_.add(std::max(row, col), std::min(row, col));
    } else {
      values[k] = v;
    }
    ++k;
  };
  const int nxu = nx_ + nu_;
  auto var_of = [&](int c, int a) { return a < nx_ ? state_variable(c) + a : control_variable(c) + (a - nx_); };
  // Which (x, u) entries feed any dynamics row: the t_f cross terms.
  std::vector<bool> used(nxu, false);
  for (int a = 0; a < nxu; ++a) {
    for (int r = 0; r < nx_; ++r) used[a] = used[a] || f_sparsity_(r, a);
  }
  double tf = 0.0;
  Eigen::VectorXd x, u, w(nx_);
  Eigen::MatrixXd hf;
  if (!structure_only) {
    tf = scaling_.tf_scale * z[final_time_variable()];
    evaluate_dynamics(z, true);
  }
  for (const IntervalInfo& iv : intervals_) {
    const double h = tf * iv.ds / 2.0;
    const double dh_dw = scaling_.tf_scale * iv.ds / 2.0;
    for (int i = 0; i < iv.n; ++i) {
      const int c = iv.first + i;
      if (!structure_only) {
        for (int r = 0; r < nx_; ++r) w(r) = -h * lambda[c * nx_ + r] / scaling_.x_scale(r);
        unscale_point(z, c, true, x, u);
        problem_.dynamics_hessian(x, u, w, hf);
        if (hf.rows() != nxu || hf.cols() != nxu) {
          throw InvalidArgument("LgrTranscription: dynamics Hessian must be (nx + nu) square");
        }
      }
      for (int a = 0; a < nxu; ++a) {
        for (int b = 0; b <= a; ++b) {
          if (!f_hess_sparsity_(a, b)) continue;
          put(var_of(c, a), var_of(c, b),
              structure_only ? 0.0 : hf(a, b) * control_scale_full_(a) * control_scale_full_(b));
        }
      }
      for (int a = 0; a < nxu; ++a) {
        if (!used[a]) continue;
        double v = 0.0;
        if (!structure_only) {
          for (int r = 0; r < nx_; ++r) {
            v -= dh_dw * lambda[c * nx_ + r] / scaling_.x_scale(r) * jacobians_[c](r, a);
          }
          v *= control_scale_full_(a);
        }
        put(final_time_variable(), var_of(c, a), v);
      }
    }
  }
  // Boundary (objective and events) on (x0, xf, tf).
  const int nb = 2 * nx_ + 1;
  Eigen::MatrixXd hb;
  if (!structure_only) {
    Eigen::VectorXd x0, xf, mu(ne_);
    double tff;
    boundary_arguments(z, x0, xf, tff);
    for (int e = 0; e < ne_; ++e) mu(e) = lambda[n_coll_ * nx_ + e] / scaling_.event_scale(e);
    problem_.boundary_hessian(x0, xf, tff, sigma / scaling_.objective_scale, mu, hb);
    if (hb.rows() != nb || hb.cols() != nb) {
      throw InvalidArgument("LgrTranscription: boundary Hessian must be (2 nx + 1) square");
    }
  }
  for (int a = 0; a < nb; ++a) {
    for (int b = 0; b <= a; ++b) {
      if (!b_hess_sparsity_(a, b)) continue;
      const double sa = a < 2 * nx_ ? scaling_.x_scale(a % nx_) : scaling_.tf_scale;
      const double sb = b < 2 * nx_ ? scaling_.x_scale(b % nx_) : scaling_.tf_scale;
      put(boundary_variable(a), boundary_variable(b), structure_only ? 0.0 : hb(a, b) * sa * sb);
    }
  }
}

std::vector<int> LgrTranscription::nonlinear_variables() const {
  // Variables that appear in a nonlinear term: states and controls with a nonzero Hessian row, t_f (it multiplies
  // f), and the boundary variables of a nonlinear objective/event.
  const int nxu = nx_ + nu_;
  std::vector<bool> nonlin(nxu, false);
  for (int a = 0; a < nxu; ++a) {
    for (int b = 0; b < nxu; ++b) nonlin[a] = nonlin[a] || f_hess_sparsity_(a, b);
    for (int r = 0; r < nx_; ++r) nonlin[a] = nonlin[a] || f_sparsity_(r, a);  // coupled with t_f
  }
  std::vector<bool> flag(n_vars_, false);
  for (int c = 0; c < n_coll_; ++c) {
    for (int a = 0; a < nxu; ++a) {
      if (nonlin[a]) flag[a < nx_ ? state_variable(c) + a : control_variable(c) + (a - nx_)] = true;
    }
  }
  for (int a = 0; a < 2 * nx_ + 1; ++a) {
    for (int b = 0; b < 2 * nx_ + 1; ++b) {
      if (b_hess_sparsity_(a, b)) flag[boundary_variable(a)] = true;
    }
  }
  flag[final_time_variable()] = true;
  std::vector<int> out;
  for (int v = 0; v < n_vars_; ++v) {
    if (flag[v]) out.push_back(v);
  }
  return out;
}

CollocatedTrajectory LgrTranscription::trajectory(const Eigen::VectorXd& z) const {
  require_size("variables", z.size(), n_vars_);
  std::vector<Eigen::MatrixXd> states, controls;
  Eigen::VectorXd x, u;
  for (const IntervalInfo& iv : intervals_) {
    Eigen::MatrixXd xs(nx_, iv.n + 1), us(nu_, iv.n);
    for (int j = 0; j <= iv.n; ++j) {
      const int p = iv.first + j;
      unscale_point(z.data(), p, false, x, u);
      xs.col(j) = x;
      if (j < iv.n) {
        unscale_point(z.data(), p, true, x, u);
        us.col(j) = u;
      }
    }
    states.push_back(std::move(xs));
    controls.push_back(std::move(us));
  }
  return CollocatedTrajectory(mesh_, scaling_.tf_scale * z(final_time_variable()), std::move(states),
                              std::move(controls));
}

Eigen::VectorXd LgrTranscription::max_defects(const Eigen::VectorXd& z) const {
  require_size("variables", z.size(), n_vars_);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(nx_);
  const double tf = scaling_.tf_scale * z(final_time_variable());
  Eigen::VectorXd x, u, f;
  for (const IntervalInfo& iv : intervals_) {
    const double h = tf * iv.ds / 2.0;
    for (int i = 0; i < iv.n; ++i) {
      const int c = iv.first + i;
      unscale_point(z.data(), c, true, x, u);
      problem_.dynamics(x, u, f);
      for (int r = 0; r < nx_; ++r) {
        double acc = 0.0;
        for (int j = 0; j <= iv.n; ++j) acc += (*iv.d)(i, j) * z(state_variable(iv.first + j) + r);
        out(r) = std::max(out(r), std::abs(acc * scaling_.x_scale(r) - h * f(r)));
      }
    }
  }
  return out;
}

double LgrTranscription::max_scaled_defect(const Eigen::VectorXd& z) const {
  return max_defects(z).cwiseQuotient(scaling_.x_scale).maxCoeff();
}

}  // namespace dragfleet::planner3d
