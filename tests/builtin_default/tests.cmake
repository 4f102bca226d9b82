# Plain `f16damage` outside the source tree runs the built-in default scenario.
if(TARGET f16damage_cli)
  add_test(NAME cli_builtin_default
           COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/builtin_default.sh $<TARGET_FILE:f16damage_cli>
                   ${PROJECT_BINARY_DIR}/builtin_default_work)
  set_tests_properties(cli_builtin_default PROPERTIES TIMEOUT 60)
endif()
