dragfleet_test(test_astro_spaceweather
  SOURCES test_constant_space_weather.cpp test_cssi_space_weather_table.cpp test_cssi_space_weather.cpp
          test_issued_space_weather.cpp
  LINKS dragfleet_astro_spaceweather)
