# libFuzzer targets for the PAD header parser, the CSV record reader and the
# CSV table reader (--requirement), built only with clang and -DMGI_FUZZ=ON
# (scripts/fuzz builds and runs them).
option(MGI_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(MGI_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  # Coverage feedback from the library code under test, not only the harness.
  target_compile_options(mgiso_obj PRIVATE -fsanitize=fuzzer-no-link)
  foreach(t fuzz_pad_header fuzz_csv fuzz_csv_table)
    add_executable(${t} EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tests/io/${t}.c)
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${t} PRIVATE mgiso_static)
  endforeach()
endif()
