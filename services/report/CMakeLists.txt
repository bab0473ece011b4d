# services/report: the self-contained report.html of a simulation or maneuver plan (the CLI writes it).
find_package(nlohmann_json REQUIRED)
dragfleet_library(dragfleet_report
  SOURCES report_page.cpp
  PUBLIC_LINKS dragfleet_web_assets
  PRIVATE_LINKS nlohmann_json::nlohmann_json)
