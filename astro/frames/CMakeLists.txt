# dragfleet_astro_frames: frames and the Earth's orientation. The IERS tables (data/iers, provenance in
# data/PROVENANCE.md) are compiled in by cmake/embed_text.cmake and parsed on first use.
set(DRAGFLEET_IERS_GENERATED ${PROJECT_BINARY_DIR}/generated/astro/frames)
set(DRAGFLEET_IERS_SOURCES)
foreach(pair "kTab52a;conventions2010_tab5.2a.txt" "kTab52b;conventions2010_tab5.2b.txt"
             "kTab52d;conventions2010_tab5.2d.txt" "kIau1980Nutation;conventions1996_tab5.1_iau1980_nutation.txt")
  list(GET pair 0 symbol)
  list(GET pair 1 file)
  set(out ${DRAGFLEET_IERS_GENERATED}/iers_${symbol}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DRAGFLEET_IERS_GENERATED}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${DRAGFLEET_DATA_DIR}/iers/${file} -DOUTPUT=${out}
            -DSYMBOL=dragfleet::astro::iers_data::${symbol} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${DRAGFLEET_DATA_DIR}/iers/${file} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding IERS table ${file}"
    VERBATIM)
  list(APPEND DRAGFLEET_IERS_SOURCES ${out})
endforeach()

dragfleet_library(dragfleet_astro_frames
  SOURCES frames.cpp frame.cpp earth_orientation.cpp state_transform.cpp cip_series.cpp iau76_fk5.cpp
          fundamental_arguments.cpp ${DRAGFLEET_IERS_SOURCES}
  PUBLIC_LINKS dragfleet_astro_time)
