# Every example program is built (top-level CMakeLists.txt) and run here:
# it must exit 0. This keeps docs/c-api.md's examples compiling and true.
file(GLOB F16D_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.c)
foreach(src ${F16D_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME example_${name} COMMAND example_${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_${name} PROPERTIES TIMEOUT 120)
endforeach()
