# The soak test: a simulated day at 1 kHz of the magnet levitation in 1 g
# (integral support) and of the eq. (19) isolator under the Table I mix
# with a biased accelerometer (leaky integrators). Outside the default
# suite (hours of CPU under ASan); run it with
#   cmake --build build --target soak
add_executable(soak_day EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tests/sim/soak_day.c)
target_include_directories(soak_day PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(soak_day PRIVATE mgiso_static)
add_custom_target(soak
  COMMAND ${CMAKE_COMMAND} -E env MGI_SRC=${CMAKE_SOURCE_DIR} $<TARGET_FILE:soak_day>
  DEPENDS soak_day
  COMMENT "soak: a simulated day at 1 kHz (see tests/sim/soak_day.c)")
