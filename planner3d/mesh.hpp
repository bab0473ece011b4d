#pragma once
// Mesh of the normalised time s = t / t_f in [0, 1] for LGR collocation, and the ph refinement rule of Patterson,
// Hager & Rao, "A ph mesh refinement method for optimal control", Optimal Control Appl. Methods 36 (2015) 398-421
// (the p- and h-refinement that GPOPS-II's hp methods build on), Sec. 3-4:
//   an interval k with N_k points and estimated relative error e_k > tol needs P_k = ceil(log(e_k / tol) / log N_k)
//   more points (their Eq. 27: the error of the Radau scheme falls like N^-p);
//   if N_k + P_k <= N_max the interval is p-refined to N_k + P_k points, otherwise it is h-refined: split into
//   B_k = max(ceil((N_k + P_k) / N_min), 2) equal subintervals of N_min points each (their Eq. 29).
// Intervals with e_k <= tol are kept.
#include <string>
#include <vector>

namespace dragfleet::planner3d {

struct Mesh {
  std::vector<double> breaks;  //!< K + 1 strictly increasing values from 0 to 1
  std::vector<int> points;     //!< K entries: LGR points per interval

  int intervals() const { return static_cast<int>(points.size()); }
  /// Sum of the points (collocation points).
  int collocation_points() const;
  /// Throws InvalidArgument describing the defect (sizes, ends, monotonicity, points out of [1, kMaxLgrPoints]).
  void validate() const;
  /// K equal intervals of n points.
  static Mesh uniform(int intervals, int n);
  /// Intervals with given break points (each with n points).
  static Mesh with_breaks(std::vector<double> breaks, int n);
};

struct MeshRefinementSettings {
  double tolerance = 1e-6;            //!< on the error measure of the transcription's estimate
  int min_points = 4;                 //!< N_min: points of a new subinterval after h-refinement
  int max_points = 12;                //!< N_max: p-refinement limit
  int max_iterations = 5;             //!< mesh iterations (solves) after the first
  int max_collocation_points = 4000;  //!< refuse to grow the mesh beyond this
  /// Path bounds that the problem does not enclose (PathBoundEnforcement::kNodes) hold at the collocation points
  /// only; between them the state and control polynomials may overshoot (near corners of a bound-riding profile).
  /// An interval whose polynomials leave a finite bound by more than this fraction of the bound's range on a fine
  /// sampling is split in two (h-refinement).
  double path_tolerance = 0.01;
  void validate() const;
};

struct MeshRefinementResult {
  Mesh mesh;
  int p_refined = 0;  //!< intervals that got more points
  int h_refined = 0;  //!< intervals that were split
  bool changed() const { return p_refined + h_refined > 0; }
};

/// The ph rule above; errors[k] is the estimate of interval k (errors.size() == mesh.intervals()). Intervals with
/// split[k] set (if given) are halved with max(N_k, N_min) points each unless the ph rule already splits them.
MeshRefinementResult refine_mesh(const Mesh& mesh, const std::vector<double>& errors,
                                 const MeshRefinementSettings& settings, const std::vector<bool>& split = {});

}  // namespace dragfleet::planner3d
