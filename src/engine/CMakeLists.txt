# The engine: physics only, no I/O, no curses or Lua. Front-ends see
# include/vbix.h alone; the internal headers beside the sources are private.
add_library(vbix_engine STATIC
  status.c
  units.c
  params.c
  crack.c
  tmd.c
  modes.c
  modes_cache.c
  vehicle.c
  road.c
  model_road.c
  model.c
  solver.c
  solver_setup.c
  solver_start.c
  runup.c
  solver_record.c
  solver_free.c
  dense.c
  propagator.c
  loads.c
  solver_out.c
  history.c
  run.c
  sweep.c
  design.c
  stats.c
  schema.c
  spectrum.c
  driveby.c
  driveby_damage.c
  frf.c
)
target_include_directories(vbix_engine
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# the time-stepping loops gain ~15 % from -O3 (bench/bench.c); -fopenmp-simd
# lets the reductions marked `omp simd` vectorise (no OpenMP runtime)
target_compile_options(vbix_engine PRIVATE -fopenmp-simd)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(vbix_engine PRIVATE -O3)
endif()
target_link_libraries(vbix_engine PUBLIC m Threads::Threads)

# White-box tests (tests/) reach the internal headers through this target.
add_library(vbix_engine_internal INTERFACE)
target_include_directories(vbix_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbix_engine_internal INTERFACE vbix_engine)
