# services/ingest: pure readers of the OD formats (CCSDS OEM KVN, JSON state vectors) and their normalisation to
# ECI/SI with plausibility checks; strict_json, the one JSON reader of every JSON entry point of dragfleetd (depth
# limit, unique keys, errors in the service's words). No I/O: text in, structured result (or an error naming
# line/keyword) out.
find_package(nlohmann_json REQUIRED)
dragfleet_library(dragfleet_ingest
  SOURCES oem_reader.cpp state_vector_reader.cpp reference_frame.cpp state_checks.cpp ingest_batch.cpp
          strict_json.cpp
  PUBLIC_LINKS dragfleet_astro_frames dragfleet_astro_time nlohmann_json::nlohmann_json)
