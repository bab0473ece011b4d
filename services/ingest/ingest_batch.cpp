#include "services/ingest/ingest_batch.hpp"

#include <algorithm>
#include <map>
#include <memory>

#include "astro/core/errors.hpp"
#include "services/ingest/reference_frame.hpp"

namespace dragfleet::ingest {

namespace {

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

std::string line_ref(int line) { return "line " + std::to_string(line); }

}  // namespace

IngestBatch batch_from_oem(const OemMessage& message, const StateLimits& limits, const astro::Epoch& now) {
  const std::shared_ptr<const astro::EarthOrientation> earth = astro::EarthOrientation::standard();
  IngestBatch batch;
  batch.format = "oem";
  batch.earth_orientation = earth->description();
  batch.originator = message.header.originator;
  for (const OemSegment& seg : message.segments) {
    const OemMetadata& m = seg.metadata;
    const std::size_t index = batch.segments.size();
    batch.segments.push_back({m.object_name, m.object_id, m.center_name, m.ref_frame, m.time_system,
                              seg.states.size(), seg.covariances.size(), line_ref(m.line)});
    const std::string frame = upper(m.ref_frame);
    std::optional<std::string> segment_reason;
    if (upper(m.center_name) != "EARTH") {
      segment_reason = "CENTER_NAME '" + m.center_name + "' is not supported: only Earth-centred ephemerides";
    }
    const std::optional<astro::Frame> kind = classify_frame(frame);
    if (!segment_reason && !kind) {
      segment_reason = "REF_FRAME '" + m.ref_frame + "' is not supported (" + accepted_frames() + ")";
    }
    for (const OemState& st : seg.states) {
      const std::string where = line_ref(st.line);
      if (segment_reason) {
        batch.rejections.push_back({where, m.object_name, *segment_reason});
        continue;
      }
      EciState eci;
      try {
        eci = to_eci(*kind, st.epoch, st.r_m, st.v_m_s, *earth);
      } catch (const DataUnavailable& e) {
        batch.rejections.push_back({where, m.object_name, e.what()});
        continue;
      }
      if (auto reason = implausible_state(eci.r_eci_m, eci.v_eci_m_s, limits)) {
        batch.rejections.push_back({where, m.object_name, *reason});
        continue;
      }
      if (auto reason = implausible_epoch(st.epoch, now, limits)) {
        batch.rejections.push_back({where, m.object_name, *reason});
        continue;
      }
      batch.vectors.push_back({m.object_name, m.object_id, std::nullopt, st.epoch, eci.r_eci_m, eci.v_eci_m_s,
                               frame, where, index, "oem"});
    }
    if (segment_reason) continue;
    for (const OemCovariance& cov : seg.covariances) {
      IncomingCovariance in;
      in.object_name = m.object_name;
      in.object_id = m.object_id;
      in.epoch = cov.epoch;
      in.frame = upper(cov.frame.value_or(m.ref_frame));
      astro::Mat6 c_si = cov.covariance_si;
      // A covariance in a frame of the state chain is stored rotated to GCRF, like the states; one in a local
      // orbital frame (RTN, ...) is kept as given with its frame name.
      if (const auto cov_frame = classify_frame(in.frame)) {
        try {
          c_si = covariance_to_eci(*cov_frame, cov.epoch, c_si, *earth);
          in.frame = "GCRF";
        } catch (const DataUnavailable& e) {
          batch.rejections.push_back({line_ref(cov.line), m.object_name, e.what()});
          continue;
        }
      }
      std::size_t k = 0;
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c <= r; ++c) in.lower_si[k++] = c_si(r, c);
      }
      in.where = line_ref(cov.line);
      in.segment = index;
      batch.covariances.push_back(in);
    }
  }
  std::map<std::size_t, std::vector<astro::Epoch>> covariance_epochs;
  for (const IncomingCovariance& c : batch.covariances) covariance_epochs[c.segment].push_back(c.epoch);
  for (auto& [segment, epochs] : covariance_epochs) std::sort(epochs.begin(), epochs.end());
  for (IncomingVector& v : batch.vectors) {
    const auto it = covariance_epochs.find(v.segment);
    if (it != covariance_epochs.end() && std::binary_search(it->second.begin(), it->second.end(), v.epoch)) {
      v.od_source = "oem_covariance";
    }
  }
  return batch;
}

IngestBatch batch_from_json(const StateVectorDocument& doc, const StateLimits& limits, const astro::Epoch& now) {
  const std::shared_ptr<const astro::EarthOrientation> earth = astro::EarthOrientation::standard();
  IngestBatch batch;
  batch.format = "json";
  batch.earth_orientation = earth->description();
  batch.fleet = doc.fleet;
  std::map<std::string, std::size_t> segment_of;          // one summary per satellite named
  std::map<std::string, const JsonStateVector*> previous;  // per satellite: epochs must increase
  for (const JsonStateVector& s : doc.states) {
    const std::string key = s.fleet.value_or(doc.fleet.value_or("")) + "/" + s.satellite;
    auto [it, fresh] = segment_of.try_emplace(key, batch.segments.size());
    if (fresh) batch.segments.push_back({s.satellite, "", "EARTH", s.frame, doc.time_system, 0, 0, s.pointer});
    ++batch.segments[it->second].states;
    const std::optional<astro::Frame> kind = classify_frame(s.frame);
    if (!kind) {
      batch.rejections.push_back(
          {s.pointer, s.satellite, "frame '" + s.frame + "' is not supported (" + accepted_frames() + ")"});
      continue;
    }
    if (auto prev = previous.find(key); prev != previous.end() && !(prev->second->epoch < s.epoch)) {
      batch.rejections.push_back({s.pointer, s.satellite,
                                  "epoch is not after the previous state of this satellite (" + prev->second->pointer +
                                      "): epochs must increase"});
      continue;
    }
    previous[key] = &s;
    EciState eci;
    try {
      eci = to_eci(*kind, s.epoch, s.r_m, s.v_m_s, *earth);
    } catch (const DataUnavailable& e) {
      batch.rejections.push_back({s.pointer, s.satellite, e.what()});
      continue;
    }
    if (auto reason = implausible_state(eci.r_eci_m, eci.v_eci_m_s, limits)) {
      batch.rejections.push_back({s.pointer, s.satellite, *reason});
      continue;
    }
    if (auto reason = implausible_epoch(s.epoch, now, limits)) {
      batch.rejections.push_back({s.pointer, s.satellite, *reason});
      continue;
    }
    batch.vectors.push_back({s.satellite, "", s.fleet ? s.fleet : doc.fleet, s.epoch, eci.r_eci_m, eci.v_eci_m_s,
                             s.frame, s.pointer, it->second, s.od_source});
  }
  return batch;
}

}  // namespace dragfleet::ingest
