# Restart tests: restarting from a checkpoint reproduces an uninterrupted run bit for bit.
set(RESTART_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${RESTART_WORK})
foreach(mode bit_for_bit from_earlier chained)
  add_test(NAME restart.${mode}
           COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py --bin ${CRATER_BIN}
                   --work ${RESTART_WORK} --scene ${CMAKE_CURRENT_SOURCE_DIR}/translate_small.toml ${mode}
           WORKING_DIRECTORY ${RESTART_WORK})
  set_tests_properties(restart.${mode} PROPERTIES TIMEOUT 60 LABELS restart)
endforeach()
# The comparison itself reports a real difference: an attribute, a value, an object.
add_test(NAME restart.compare_detects_differences
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_detects.py --bin ${CRATER_BIN}
                 --work ${RESTART_WORK} --scene ${PROJECT_SOURCE_DIR}/pipelines/hydro/sod.toml
         WORKING_DIRECTORY ${RESTART_WORK})
set_tests_properties(restart.compare_detects_differences PROPERTIES TIMEOUT 60 LABELS restart)
