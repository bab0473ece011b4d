#pragma once
// The space weather as a forecaster knows it at an issue epoch t0: what was observed up to t0, and beyond it a
// forecast. A controller replaying a past campaign against a history file must not read the indices observed after
// its own cycle: the density it plans with over the horizon would be the truth's own (the simulator's truth flies
// the observed record), and its phasing plans and predictions would be better than any operator's.
//
// Beyond t0 (epoch > t0):
//   - where the history itself has no observation there (CSSI's DAILY_PREDICTED / MONTHLY_PREDICTED records, a
//     held last value, a constant source), its values stand: that is the producer's own forecast, and in real time
//     (t0 = now, the file's observations ending before it) this class changes nothing;
//   - where the history holds an observation (a replay: the file was written after t0), persistence of what was
//     known at t0: F10.7 and F10.7A = the mean of the 81 daily F10.7 observed up to t0 (the previous-day fluxes of
//     the 81 days ending on t0's day), Ap and every 3-hourly ap = the mean daily Ap of the 27 complete days before
//     t0's day (one solar rotation). Persistence is the no-skill baseline of forecasting: it knows neither the
//     solar cycle's trend nor the coming rotation's active regions nor the storms; source = kHeldLastValue.
// At or before t0 the history's indices unchanged, bit for bit. Days before the history's first record are skipped
// in the means (all of them: the history's indices at t0).
#include <memory>

#include "astro/spaceweather/space_weather.hpp"

namespace dragfleet::astro {

class IssuedSpaceWeather final : public SpaceWeather {
 public:
  /// Throws InvalidArgument for a null history; DataUnavailable if t0 is before the history's first record.
  IssuedSpaceWeather(std::shared_ptr<const SpaceWeather> history, const Epoch& issued);
  /// Not issued yet: at() throws InvalidArgument until reissue() (a loop that issues at each cycle's epoch).
  explicit IssuedSpaceWeather(std::shared_ptr<const SpaceWeather> history);

  SpaceWeatherIndices at(const Epoch& epoch) const override;

  /// Issues the forecast again at t0 (the next cycle). Not to be called while another thread reads at().
  void reissue(const Epoch& issued);
  const Epoch& issued() const { return issued_; }
  /// The persistence forecast beyond t0 (where the history holds observations there).
  const SpaceWeatherIndices& persistence() const { return persistence_; }

  static constexpr int kFluxDays = 81;  //!< [days] F10.7 averaged for the forecast
  static constexpr int kApDays = 27;    //!< [days] daily Ap averaged for the forecast (one solar rotation)

 private:
  std::shared_ptr<const SpaceWeather> history_;
  bool is_issued_ = false;
  Epoch issued_;
  SpaceWeatherIndices persistence_;
};

}  // namespace dragfleet::astro
