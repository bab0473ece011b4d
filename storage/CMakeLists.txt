# storage/: SQLite schema, migrations, RAII connection/transaction, repositories mapping domain types to rows.
# See docs/ARCHITECTURE.md. Depends on astro (Epoch, vector types) only.
find_package(SQLite3 REQUIRED)
dragfleet_library(dragfleet_storage
  SOURCES database.cpp transaction.cpp connection_pool.cpp epoch_codec.cpp migrations.cpp fleet_repository.cpp
          state_vector_repository.cpp plan_repository.cpp job_repository.cpp maneuver_repository.cpp
          token_repository.cpp element_set_repository.cpp
  PUBLIC_LINKS dragfleet_astro_time dragfleet_astro_core
  PRIVATE_LINKS SQLite::SQLite3)
