#pragma once
// Readers of the SGP4 verification set of Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3"
// (AIAA 2006-6753), vendored in tests/data/sgp4 (SGP4-VER.TLE: element sets with start/stop/step in minutes after
// column 69 of line 2; tcppver.out: the paper's C++ output per case, "NNNNN xx" then "tsince x y z vx vy vz ..."
// in min, km, km/s).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "astro/core/vector_types.hpp"

namespace dragfleet::astro::sgp4::test {

struct VerificationCase {
  std::string line1, line2;  //!< line 2 cut to its 69 columns
  double start_min = 0, stop_min = 0, step_min = 0;
};

struct VerificationRow {
  double tsince_min = 0;
  Vec3 r_km = Vec3::Zero(), v_km_s = Vec3::Zero();
};

struct VerificationBlock {
  int catalog_number = 0;
  std::vector<VerificationRow> rows;
};

inline std::string read_test_file(const std::string& name) {
  std::ifstream in(std::string(DRAGFLEET_TEST_DATA_DIR) + "/sgp4/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<VerificationCase> read_verification_cases() {
  std::istringstream in(read_test_file("SGP4-VER.TLE"));
  std::vector<VerificationCase> out;
  std::string line, previous;
  while (std::getline(in, line)) {
    if (line.rfind("2 ", 0) == 0 && previous.rfind("1 ", 0) == 0) {
      VerificationCase c;
      c.line1 = previous;
      c.line2 = line.substr(0, 69);
      std::istringstream times(line.substr(69));
      times >> c.start_min >> c.stop_min >> c.step_min;
      out.push_back(c);
    }
    previous = line;
  }
  return out;
}

inline std::vector<VerificationBlock> read_verification_output() {
  std::istringstream in(read_test_file("tcppver.out"));
  std::vector<VerificationBlock> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("xx") != std::string::npos) {
      out.push_back({std::stoi(line), {}});
      continue;
    }
    std::istringstream f(line);
    VerificationRow r;
    if (f >> r.tsince_min >> r.r_km.x() >> r.r_km.y() >> r.r_km.z() >> r.v_km_s.x() >> r.v_km_s.y() >>
        r.v_km_s.z()) {
      out.back().rows.push_back(r);
    }
  }
  return out;
}

}  // namespace dragfleet::astro::sgp4::test
