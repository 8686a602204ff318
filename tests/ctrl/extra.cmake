# The controller core's tests a second time in single precision: each
# tests/ctrl/test_*.c is also built as <name>_float, compiled with
# MGI_CTRL_FLOAT=1 (from mgiso_ctrl_float's interface) and linked with the
# float core FIRST, so every mgi_ctrl symbol resolves there; mgiso_static
# comes after only for hosted references (include/mgiso/magnet.h).
file(GLOB MGI_CTRL_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/ctrl/test_*.c)
foreach(src ${MGI_CTRL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name}_float ${src})
  target_include_directories(${name}_float PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name}_float PRIVATE mgiso_ctrl_float mgiso_static PkgConfig::CMOCKA)
  add_test(NAME ctrl/${name}_float COMMAND ${name}_float)
  set_tests_properties(ctrl/${name}_float PROPERTIES
    ENVIRONMENT "MGI_SRC=${CMAKE_SOURCE_DIR};MGI_BIN=${CMAKE_BINARY_DIR}")
endforeach()

# The controller step benchmark in float too (bench/ctrl_step.c builds as
# bench_ctrl_step in double through the top-level bench glob); built on
# demand by scripts/bench.d/20-ctrl.sh.
add_executable(bench_ctrl_step_float EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/ctrl_step.c)
target_link_libraries(bench_ctrl_step_float PRIVATE mgiso_ctrl_float)
