// The pruning of the plan's close-approach screening (controller/close_approach_bound.hpp, plan_screening.hpp)
// against the exact screening. The reference is an independent brute-force path: every satellite propagated with
// the controller's full models (EGM96 10x10, NRLMSISE-00 with the CSSI file's space weather, the plan's drag
// schedules), every pair's distance evaluated every 10 s of the span on the Hermite interpolant of the 300 s
// samples (interpolation error ~3e-5 of the separation, close_approach_screen.hpp) - no bound, no bracketing.
// Checked on random flocks of 12 (near-circular, nearly coplanar, along-track spreads and drift rates of a
// phasing campaign, random high-drag windows):
// - every pair's lower bound is below its brute-force minimum (the bound holds);
// - the pruned screening finds exactly the approaches of the unpruned one (same pairs, epochs, distances, passes)
//   and the same exact pair minima for the pairs it propagated;
// - pruning happens (the test exercises the bound, not only its fallback).
// Epochs: the flock2p and flock3p deployments (2016-06-22, 2017-02-15; solar minimum), the Halloween storms
// (2003-10-29, Ap up to 300: the drag bound's worst case) at 400 km, and solar maximum (2001-11-06) at 350 km.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "astro/core/constants.hpp"
#include "astro/elements/keplerian_conversion.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "controller/close_approach_bound.hpp"
#include "controller/model_factory.hpp"
#include "controller/plan_screening.hpp"

namespace dragfleet::controller {
namespace {

std::shared_ptr<const astro::SpaceWeather> cssi() {
  static const auto sw = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
    std::stringstream text;
    text << in.rdbuf();
    return std::make_shared<astro::CssiSpaceWeather>(
        astro::parse_cssi_space_weather(text.str(), "SpaceWeather-All-v1.2.txt"));
  }();
  return sw;
}

struct Fleet {
  PhasingCyclePlan plan;
  std::vector<estimator::SatelliteOd> od;
  std::vector<PhasingSatelliteConfig> bcs;
};

/// 12 satellites at `altitude_m`, i = 97.4 deg: along-track spread over `spread_deg`, semi-major axes within
/// +-`da_m`, eccentricities up to 2e-3, node offsets up to 1e-4 rad, random 10-40 % high-drag windows; two of them
/// set up to cross 300 m apart in radius about a day into the span.
Fleet random_fleet(std::uint64_t seed, const astro::Epoch& epoch, double altitude_m, double spread_deg, double da_m) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double a0 = astro::constants::kEarthRadius + altitude_m;
  const double deg = astro::constants::kPi / 180.0;
  Fleet f;
  f.plan.epoch = epoch;
  f.plan.status = CycleStatus::kPlanned;
  for (int k = 0; k < 12; ++k) {
    const std::string id = "sat-" + std::to_string(k);
    astro::Keplerian el;
    el.epoch = epoch;
    el.a_m = a0 + da_m * (2.0 * unit(rng) - 1.0);
    el.e = 2e-3 * unit(rng);
    el.i_rad = 97.4 * deg;
    el.raan_rad = 1e-4 * (2.0 * unit(rng) - 1.0);
    el.argp_rad = 2.0 * astro::constants::kPi * unit(rng);
    el.M_rad = spread_deg * deg * unit(rng) - el.argp_rad;
    if (k == 11) {  // the crossing: 300 m above sat-10, ahead by what sat-10 gains in ~1 day
      const astro::Keplerian prev = astro::cartesian_to_keplerian(f.od[10].state);
      el = prev;
      el.a_m = prev.a_m + 300.0;
      const double n10 = std::sqrt(astro::constants::kMuEarth / std::pow(prev.a_m, 3));
      const double n11 = std::sqrt(astro::constants::kMuEarth / std::pow(el.a_m, 3));
      el.M_rad = prev.M_rad + (n10 - n11) * (0.9 + 0.3 * unit(rng)) * 86400.0;
    }
    f.od.push_back({id, astro::keplerian_to_cartesian(el)});
    f.bcs.push_back({id, 60.0, 20.0});
    SatelliteCommandPlan sp;
    sp.id = id;
    std::vector<DragWindow> windows;
    for (double t = 0.0; t < 3.0 * 86400.0; t += 5400.0) {
      const double on = (0.1 + 0.3 * unit(rng)) * 5400.0;
      windows.push_back({epoch + t, epoch + t + on, 1.0});
    }
    sp.schedule = HighDragSchedule(windows);
    f.plan.satellites.push_back(sp);
  }
  return f;
}

struct Case {
  const char* name;
  astro::Epoch epoch;
  double altitude_m, spread_deg, da_m;
};

TEST(CloseApproachBound, HoldsAgainstBruteForceAndPruningKeepsTheApproaches) {
  const auto gravity = make_gravity("egm96:10x10");
  const auto atmosphere = make_atmosphere("nrlmsise00", cssi());
  const Case cases[] = {
      {"flock2p", astro::Epoch::from_utc(2016, 6, 22), 510e3, 60.0, 2000.0},
      {"flock3p", astro::Epoch::from_utc(2017, 2, 15), 505e3, 360.0, 1000.0},
      {"halloween-storm", astro::Epoch::from_utc(2003, 10, 28), 400e3, 90.0, 2000.0},
      {"solar-max", astro::Epoch::from_utc(2001, 11, 5), 350e3, 360.0, 3000.0},
  };
  PlanScreeningOptions exact;
  exact.prune_far_pairs = false;
  const PlanScreeningOptions pruned;
  int pairs_pruned = 0, pairs_total = 0, approaches = 0;
  double worst_ratio = 0.0;  // bound / brute-force minimum, over the pairs with a bound
  for (const Case& c : cases) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
      const Fleet f = random_fleet(seed, c.epoch, c.altitude_m, c.spread_deg, c.da_m);
      const std::vector<SampledTrajectory> tracks = predict_plan_trajectories(
          f.plan, f.od, f.bcs, gravity, atmosphere, exact.span_s, exact.sample_step_s);
      std::vector<ApproachBoundSatellite> in;
      for (const auto& o : f.od) in.push_back({o.id, o.state, 20.0});
      const std::vector<double> bound = pair_distance_lower_bounds(in, *atmosphere, f.plan.epoch + exact.span_s);
      const std::size_t n = tracks.size();
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
          double brute = std::numeric_limits<double>::infinity();
          for (double t = 0.0; t <= exact.span_s; t += 10.0) {
            const astro::Epoch e = f.plan.epoch + t;
            brute = std::min(brute, (interpolate_state(tracks[j], e).r_eci_m - interpolate_state(tracks[i], e).r_eci_m).norm());
          }
          const double b = bound[i * n + j];
          EXPECT_LE(b, brute) << tracks[i].id << "/" << tracks[j].id;
          if (b > 0.0) worst_ratio = std::max(worst_ratio, b / brute);
          ++pairs_total;
        }
      }
      const CloseApproachScreen full = screen_plan(f.plan, f.od, f.bcs, gravity, atmosphere, exact);
      const CloseApproachScreen fast = screen_plan(f.plan, f.od, f.bcs, gravity, atmosphere, pruned);
      ASSERT_EQ(fast.approaches.size(), full.approaches.size());
      for (std::size_t k = 0; k < full.approaches.size(); ++k) {
        const CloseApproach& x = full.approaches[k];
        const CloseApproach& y = fast.approaches[k];
        EXPECT_EQ(y.first_id, x.first_id);
        EXPECT_EQ(y.second_id, x.second_id);
        EXPECT_EQ(y.epoch, x.epoch);
        EXPECT_EQ(y.distance_m, x.distance_m);
        EXPECT_EQ(y.radial_m, x.radial_m);
        EXPECT_EQ(y.passes, x.passes);
      }
      approaches += static_cast<int>(full.approaches.size());
      EXPECT_EQ(fast.from, full.from);
      EXPECT_EQ(fast.to, full.to);
      ASSERT_EQ(fast.pair_minima.size(), full.pair_minima.size());
      for (std::size_t k = 0; k < full.pair_minima.size(); ++k) {
        const PairMinimum& x = full.pair_minima[k];
        const PairMinimum& y = fast.pair_minima[k];
        EXPECT_EQ(y.first_id, x.first_id);
        EXPECT_EQ(y.second_id, x.second_id);
        if (y.lower_bound) {
          ++pairs_pruned;
          EXPECT_GT(y.distance_m, 2.0 * pruned.approach.threshold_m);
          EXPECT_LE(y.distance_m, x.distance_m);
        } else {
          EXPECT_EQ(y.epoch, x.epoch);
          EXPECT_EQ(y.distance_m, x.distance_m);
        }
      }
      EXPECT_EQ(close_approach_warning(fast), close_approach_warning(full));
    }
  }
  RecordProperty("pairs", pairs_total);
  RecordProperty("pairs_pruned", pairs_pruned);
  RecordProperty("approaches", approaches);
  RecordProperty("worst_bound_over_minimum", std::to_string(worst_ratio));
  EXPECT_GT(pairs_pruned, pairs_total / 4);
  EXPECT_GT(approaches, 0);
}

// No bound where it is not argued: a satellite at another epoch, an eccentric one, planes far apart.
TEST(CloseApproachBound, NoBoundOutsideItsAssumptions) {
  const auto atmosphere = make_atmosphere("exponential", nullptr);
  const astro::Epoch t0 = astro::Epoch::from_utc(2016, 6, 22);
  const double a = astro::constants::kEarthRadius + 500e3;
  auto circle = [&](double u, double raan, double e, const astro::Epoch& at) {
    astro::Keplerian el;
    el.epoch = at;
    el.a_m = a;
    el.e = e;
    el.i_rad = 1.7;
    el.raan_rad = raan;
    el.argp_rad = 0.0;
    el.M_rad = u;
    return astro::keplerian_to_cartesian(el);
  };
  const std::vector<ApproachBoundSatellite> sats = {
      {"a", circle(0.0, 0.0, 1e-3, t0), 20.0},
      {"b", circle(1.0, 0.0, 1e-3, t0), 20.0},          // 1 rad ahead: bounded far
      {"late", circle(2.0, 0.0, 1e-3, t0 + 60.0), 20.0},  // another epoch
      {"eccentric", circle(3.0, 0.0, 0.05, t0), 20.0},
      {"tilted", circle(4.0, 0.1, 1e-3, t0), 20.0},     // planes ~0.1 rad apart
  };
  const auto bound = pair_distance_lower_bounds(sats, *atmosphere, t0 + 2.0 * 86400.0);
  const std::size_t n = sats.size();
  EXPECT_GT(bound[0 * n + 1], 1e6);
  for (std::size_t j = 2; j < n; ++j) EXPECT_EQ(bound[0 * n + j], 0.0) << sats[j].id;
}

}  // namespace
}  // namespace dragfleet::controller
