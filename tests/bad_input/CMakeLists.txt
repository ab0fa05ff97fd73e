# Bad-input corpus: one ctest per file in cases/ (bad_input.<file name>). Each must make
# crater-pre or crater-solve exit 2 with one line on stderr that names the file, the key
# and the reason, and write no checkpoint. See run_case.py for the case format.
set(BAD_INPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(BAD_INPUT_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${BAD_INPUT_WORK})
set(BAD_INPUT_RUN ${SYSTEM_PYTHON} ${BAD_INPUT_DIR}/run_case.py --bin ${CRATER_BIN} --work ${BAD_INPUT_WORK})

# The good scene passes and its checkpoint restarts; the checkpoint cases break copies of it.
add_test(NAME bad_input.setup_good_checkpoint COMMAND ${BAD_INPUT_RUN} --setup ${BAD_INPUT_DIR}/good.toml
         WORKING_DIRECTORY ${BAD_INPUT_WORK})
set_tests_properties(bad_input.setup_good_checkpoint PROPERTIES FIXTURES_SETUP bad_input_good TIMEOUT 30)
# The multimaterial and hydro scenes that the mm_*, hydro_* and set_* cases break.
add_test(NAME bad_input.setup_good_scenes COMMAND ${BAD_INPUT_RUN} --check-good ${BAD_INPUT_DIR}/good_multimaterial.toml
         ${BAD_INPUT_DIR}/good_hydro.toml WORKING_DIRECTORY ${BAD_INPUT_WORK})
set_tests_properties(bad_input.setup_good_scenes PROPERTIES FIXTURES_SETUP bad_input_good TIMEOUT 30)

file(GLOB BAD_INPUT_CASES CONFIGURE_DEPENDS ${BAD_INPUT_DIR}/cases/*.toml ${BAD_INPUT_DIR}/cases/*.ckpt
     ${BAD_INPUT_DIR}/cases/*.args)
foreach(case ${BAD_INPUT_CASES})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME bad_input.${name} COMMAND ${BAD_INPUT_RUN} ${case} WORKING_DIRECTORY ${BAD_INPUT_WORK})
  set_tests_properties(bad_input.${name} PROPERTIES FIXTURES_REQUIRED bad_input_good TIMEOUT 30 LABELS bad_input)
endforeach()
