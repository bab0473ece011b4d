# services/ingest: pure readers of the OD formats (CCSDS OEM KVN, JSON state vectors) and their normalisation to
# ECI/SI with plausibility checks; strict_json, the one JSON reader of every JSON entry point of dragfleetd (depth
# limit, unique keys, errors in the service's words). No I/O: text in, structured result (or an error naming
# line/keyword) out.
find_package(nlohmann_json REQUIRED)
dragfleet_library(dragfleet_ingest
  SOURCES oem_reader.cpp state_vector_reader.cpp reference_frame.cpp state_checks.cpp ingest_batch.cpp
          strict_json.cpp element_set_batch.cpp
  PUBLIC_LINKS dragfleet_astro_frames dragfleet_astro_time nlohmann_json::nlohmann_json)
# CCSDS OMM (KVN, XML, CelesTrak/Space-Track JSON) with SGP4 mean elements, read into astro::sgp4::GpElementSet.
target_sources(dragfleet_ingest PRIVATE omm_message.cpp omm_kvn_reader.cpp omm_xml_reader.cpp omm_json_reader.cpp
                                        xml_element_reader.cpp)
target_link_libraries(dragfleet_ingest PUBLIC dragfleet_astro_sgp4)
