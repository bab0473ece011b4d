#include "astro/spaceweather/issued_space_weather.hpp"

#include <utility>

#include "astro/core/errors.hpp"

namespace dragfleet::astro {

namespace {

constexpr double kDay = 86400.0;

/// The history's indices at `epoch`, or nothing before its first record.
bool indices_at(const SpaceWeather& history, const Epoch& epoch, SpaceWeatherIndices& out) {
  try {
    out = history.at(epoch);
    return true;
  } catch (const DataUnavailable&) {
    return false;
  }
}

}  // namespace

IssuedSpaceWeather::IssuedSpaceWeather(std::shared_ptr<const SpaceWeather> history) : history_(std::move(history)) {
  if (!history_) throw InvalidArgument("issued space weather: no history");
}

IssuedSpaceWeather::IssuedSpaceWeather(std::shared_ptr<const SpaceWeather> history, const Epoch& issued)
    : IssuedSpaceWeather(std::move(history)) {
  reissue(issued);
}

void IssuedSpaceWeather::reissue(const Epoch& issued) {
  const SpaceWeatherIndices now = history_->at(issued);  // DataUnavailable before the first record
  issued_ = issued;
  // F10.7: the previous-day flux of each of the 81 days ending on t0's day - the daily fluxes observed to t0.
  // Ap: the daily Ap of the 27 complete days before t0's day. One pass back from t0, up to the first record.
  static_assert(kApDays < kFluxDays);
  double flux = 0.0, ap = 0.0;
  int flux_days = 0, ap_days = 0;
  for (int k = 0; k < kFluxDays; ++k) {
    SpaceWeatherIndices d;
    if (!indices_at(*history_, issued - k * kDay, d)) break;
    flux += d.f107_prev_day_sfu;
    ++flux_days;
    if (k >= 1 && k <= kApDays) {
      ap += d.ap_daily;
      ++ap_days;
    }
  }
  SpaceWeatherIndices p = now;
  p.f107_prev_day_sfu = p.f107a_81d_sfu = flux_days > 0 ? flux / flux_days : now.f107_prev_day_sfu;
  p.ap_daily = ap_days > 0 ? ap / ap_days : now.ap_daily;
  p.ap_history.fill(p.ap_daily);
  p.source = SpaceWeatherSource::kHeldLastValue;
  persistence_ = p;
  is_issued_ = true;
}

SpaceWeatherIndices IssuedSpaceWeather::at(const Epoch& epoch) const {
  if (!is_issued_) {
    throw InvalidArgument("issued space weather: read before it was issued (reissue at the cycle epoch)");
  }
  SpaceWeatherIndices s = history_->at(epoch);
  if (epoch <= issued_ || s.source != SpaceWeatherSource::kObserved) return s;
  return persistence_;
}

}  // namespace dragfleet::astro
