# The REPL on a real terminal (tmux): completion, Ctrl-C, history.
if(TARGET f16damage_cli)
  add_test(NAME cli_repl_tty
           COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/repl_tty.sh $<TARGET_FILE:f16damage_cli>
                   ${PROJECT_BINARY_DIR}/repl_tty_work)
  set_tests_properties(cli_repl_tty PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()
