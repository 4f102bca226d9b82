# Every example program is built (top-level CMakeLists.txt) and run here:
# it must exit 0. This keeps docs/c-api.md's examples compiling and true.
file(GLOB F16D_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.c)
foreach(src ${F16D_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME example_${name} COMMAND example_${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_${name} PROPERTIES TIMEOUT 120)
endforeach()

# The README's scenario example stays identical to a file that runs.
if(TARGET f16damage_cli)
  add_test(NAME readme_scenario
           COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/readme_scenario.sh $<TARGET_FILE:f16damage_cli>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/readme_work)
  set_tests_properties(readme_scenario PROPERTIES TIMEOUT 120)
endif()
