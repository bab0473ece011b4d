dragfleet_bench(bench_astro_atmosphere SOURCES bench_nrlmsise00.cpp LINKS dragfleet_astro_atmosphere
                dragfleet_astro_spaceweather)
target_compile_definitions(bench_astro_atmosphere PRIVATE DRAGFLEET_DATA_DIR="${DRAGFLEET_DATA_DIR}")
