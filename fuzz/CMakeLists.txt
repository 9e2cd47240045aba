# libFuzzer targets (clang only). VPRBENCH_FUZZ is declared at the top level, which also instruments
# vprbench_lib with -fsanitize=fuzzer-no-link,address,undefined. See fuzz/README.md.
if(VPRBENCH_FUZZ)
  # What each target links: the smallest module that holds the code it feeds, so that building one target
  # compiles (and instruments) only that much; a target not named here links all of vprbench_lib.
  set(VPRBENCH_FUZZ_LINK_csv_ground_truth_fuzz vprbench_dataset)
  file(GLOB VPRBENCH_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
  foreach(src ${VPRBENCH_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    if(DEFINED VPRBENCH_FUZZ_LINK_${name})
      target_link_libraries(${name} PRIVATE ${VPRBENCH_FUZZ_LINK_${name}})
    else()
      target_link_libraries(${name} PRIVATE vprbench_lib)
    endif()
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()
