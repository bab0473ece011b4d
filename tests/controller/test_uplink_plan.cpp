// Uplink at contacts (controller/uplink_plan.hpp) and the ground-station network reader
// (controller/ground_station_network.hpp). The property the operations issue asks for (issue 24): over random
// plans, on-board schedules and contacts, nothing sent at an uplink starts before the contact's upload has ended,
// the satellite flies exactly its on-board commands before then and exactly the plan after.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "controller/ground_station_network.hpp"
#include "controller/uplink_plan.hpp"

namespace dragfleet::controller {
namespace {

const astro::Epoch kT0 = astro::Epoch::from_utc(2024, 3, 1);

Contact contact(const char* station, double rise_s, double set_s) {
  Contact c;
  c.station = station;
  c.satellite = "s";
  c.rise = kT0 + rise_s;
  c.set = kT0 + set_s;
  c.culmination = kT0 + 0.5 * (rise_s + set_s);
  return c;
}

TEST(ChooseUplink, TheFirstContactTheUploadFitsInAfterTheCommandsAreReady) {
  const std::vector<Contact> contacts = {contact("late", 9000, 9600), contact("short", 3000, 3050),
                                         contact("early", 1000, 1500), contact("in-progress", 1700, 2400)};
  // Ready at 0: "early" (rise 1000) -> effective 1060.
  auto u = choose_uplink(contacts, kT0, 60.0);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->station, "early");
  EXPECT_DOUBLE_EQ(u->effective - kT0, 1060.0);
  // Ready at 1450: 50 s left of "early" is not enough; "in-progress" from its rise 1700.
  u = choose_uplink(contacts, kT0 + 1450.0, 60.0);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->station, "in-progress");
  EXPECT_DOUBLE_EQ(u->effective - kT0, 1760.0);
  // Ready inside a pass: the upload starts at once; the commands act from the next whole second.
  u = choose_uplink(contacts, kT0 + 2000.25, 60.0);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->station, "in-progress");
  EXPECT_DOUBLE_EQ(u->effective - kT0, 2061.0);
  EXPECT_EQ(u->effective.tai_fraction_seconds(), 0.0);
  // A 50 s pass never carries a 60 s upload; after the last pass, nothing.
  u = choose_uplink(contacts, kT0 + 2400.0, 60.0);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->station, "late");
  EXPECT_FALSE(choose_uplink(contacts, kT0 + 9590.0, 60.0).has_value());
  EXPECT_FALSE(choose_uplink({}, kT0, 60.0).has_value());
}

HighDragSchedule random_schedule(std::mt19937_64& rng, double from_s, double to_s) {
  std::uniform_real_distribution<double> u(from_s, to_s);
  std::uniform_int_distribution<int> n(0, 6);
  std::vector<DragWindow> w;
  const int k = n(rng);
  std::vector<double> edges;
  for (int i = 0; i < 2 * k; ++i) edges.push_back(u(rng));
  std::sort(edges.begin(), edges.end());
  for (int i = 0; i + 1 < 2 * k; i += 2) {
    if (edges[i + 1] > edges[i]) w.push_back({kT0 + edges[i], kT0 + edges[i + 1], (i / 2) % 3 == 0 ? 0.5 : 1.0});
  }
  return HighDragSchedule(std::move(w));
}

TEST(UplinkProperty, NothingSentStartsBeforeTheUploadAndTheFlownScheduleIsOnBoardThenPlan) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> t(0.0, 2.0 * 86400.0);
  int uplinked = 0, missed = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const HighDragSchedule on_board = random_schedule(rng, -86400.0, 2.0 * 86400.0);
    const HighDragSchedule planned = random_schedule(rng, 0.0, 3.0 * 86400.0);
    std::vector<Contact> contacts;
    for (int k = 0; k < 4; ++k) {
      const double rise = t(rng);
      contacts.push_back(contact("g", rise, rise + std::uniform_real_distribution<double>(10.0, 700.0)(rng)));
    }
    const astro::Epoch ready = kT0 + std::uniform_real_distribution<double>(0.0, 43200.0)(rng);
    const double duration = std::uniform_real_distribution<double>(0.0, 300.0)(rng);
    const auto uplink = choose_uplink(contacts, ready, duration);
    const HighDragSchedule flown = flown_after_uplink(on_board, planned, uplink);
    if (!uplink) {
      ++missed;
      EXPECT_EQ(flown.windows().size(), on_board.windows().size());
      continue;
    }
    ++uplinked;
    // The contact used is one of the predicted ones and the upload fits in it after `ready`.
    EXPECT_GE(uplink->effective - std::max(uplink->rise, ready), duration - 1e-6);
    EXPECT_LT(uplink->effective - std::max(uplink->rise, ready), duration + 1.0);
    EXPECT_EQ(uplink->effective.tai_fraction_seconds(), 0.0);
    EXPECT_LE(uplink->effective, uplink->set);
    for (const auto& w : windows_to_send(flown, *uplink)) {
      EXPECT_GE(w.start, uplink->effective) << "trial " << trial;
      EXPECT_GE(w.start - uplink->rise, duration - 1e-6) << "trial " << trial;
    }
    for (int k = 0; k < 50; ++k) {
      const astro::Epoch x = kT0 + std::uniform_real_distribution<double>(-86400.0, 3.0 * 86400.0)(rng);
      // A partial-duty window of the plan already running at `effective` is sent from `effective`: its pulses
      // (duty x P at the start of every period P of the window) restart there, with the same duty.
      const bool restarted = std::any_of(planned.windows().begin(), planned.windows().end(), [&](const auto& w) {
        return w.duty < 1.0 && w.start < uplink->effective && x >= w.start && x < w.end;
      });
      if (x >= uplink->effective && restarted) continue;
      const bool expected = x < uplink->effective ? on_board.high_drag_at(x) : planned.high_drag_at(x);
      EXPECT_EQ(flown.high_drag_at(x), expected) << "trial " << trial << " at " << (x - kT0) << " s";
    }
  }
  EXPECT_GT(uplinked, 1000);
  EXPECT_GT(missed, 0);
}

TEST(GroundStationNetwork, ReadsTheBundledGeoJsonAndSelectsStations) {
  const std::string doc = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","geometry":{"type":"Point","coordinates":[15.4,78.23]},"properties":{"name":"Svalbard"}},
    {"type":"Feature","geometry":{"type":"Point","coordinates":[18.9,69.65,100]},"properties":{"name":"Tromso"}}]})";
  const auto all = parse_ground_station_network(doc, "t", 5.0 * astro::constants::kDegToRad);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].name, "Tromso");
  EXPECT_DOUBLE_EQ(all[1].altitude_m, 100.0);
  EXPECT_DOUBLE_EQ(all[0].latitude_rad, 78.23 * astro::constants::kDegToRad);
  const auto one = select_ground_stations(all, {"Tromso"}, "t");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "Tromso");
  EXPECT_THROW((void)select_ground_stations(all, {"Kiruna"}, "t"), InvalidArgument);
  for (const std::string bad : {"[]", "{\"features\":[]}", "{\"features\":[{\"geometry\":{\"type\":\"Point\"}}]}",
                                R"({"features":[{"geometry":{"type":"Point","coordinates":[0,95]},"properties":{"name":"x"}}]})"}) {
    EXPECT_THROW((void)parse_ground_station_network(bad, "t", 0.0), InvalidArgument) << bad;
  }
}

}  // namespace
}  // namespace dragfleet::controller
