# The staged pipeline end to end on a coarse translate scene: pre -> solve -> post, then
# the products checked (summary.json figures, VTK files read back by VTK itself).
set(PIPE_DIR ${CMAKE_CURRENT_BINARY_DIR}/translate)
add_test(NAME pipeline.translate_stages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/translate_stages.sh ${CRATER_BIN}
                 ${PROJECT_SOURCE_DIR}/pipelines/translate/translate.toml ${PIPE_DIR})
add_test(NAME pipeline.translate_products
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_products.py ${PIPE_DIR})
set_tests_properties(pipeline.translate_stages PROPERTIES FIXTURES_SETUP translate_run)
set_tests_properties(pipeline.translate_products PROPERTIES FIXTURES_REQUIRED translate_run)

# Hydro mode through the stages: Sod's tube (plateaus and shock position against the exact
# solution), restart bit for bit, and a non-physical state stopping the run cleanly.
set(SOD_SCENE ${PROJECT_SOURCE_DIR}/pipelines/hydro/sod.toml)
add_test(NAME pipeline.sod_stages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sod_stages.sh ${CRATER_BIN} ${SOD_SCENE}
                 ${CMAKE_CURRENT_BINARY_DIR}/sod ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME pipeline.hydro_restart_bit_for_bit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hydro_restart.sh ${CRATER_BIN} ${SOD_SCENE}
                 ${CMAKE_CURRENT_BINARY_DIR}/hydro_restart ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME pipeline.hydro_nonphysical_stops
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hydro_nonphysical.sh ${CRATER_BIN} ${SOD_SCENE}
                 ${CMAKE_CURRENT_BINARY_DIR}/hydro_nonphysical)
set_tests_properties(pipeline.translate_stages pipeline.translate_products pipeline.sod_stages
                     pipeline.hydro_restart_bit_for_bit pipeline.hydro_nonphysical_stops
                     PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")

# The scene shown in README.md stays valid.
add_test(NAME pipeline.readme_scene_valid
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/readme_scene.py
                 ${PROJECT_SOURCE_DIR}/README.md ${CRATER_BIN}/crater-pre)

# Values beyond the material models' range (melt, Johnson-Cook reference temperature, the
# EOS's calibrated speed): a warning line each from crater-pre and --check, exit 0.
add_test(NAME pipeline.pre_range_warnings
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/range_warnings.py ${CRATER_BIN}/crater-pre
                 ${PROJECT_SOURCE_DIR}/tests/bad_input/good_multimaterial.toml ${CMAKE_CURRENT_BINARY_DIR}/range_warnings)
# make bench's runner end to end at tiny sizes (the figures are not checked: timings).
add_test(NAME pipeline.bench_smoke
         COMMAND ${SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/bench/run_bench.py --bin ${CRATER_BIN} --quick
                 --out ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke)
set_tests_properties(pipeline.bench_smoke PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")

# crater-post's cracks and fragments: a cylinder cut in two by a crack added to a
# checkpoint (metrics.cracks, two fragments, cracks.csv, the _cracks.vtp read back by VTK),
# and two intact bodies (one fragment each); the fragments' mass against the budget's.
add_test(NAME pipeline.cracks_post
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cracks_post.py --bin ${CRATER_BIN}
                 --scenes ${CMAKE_CURRENT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/cracks_post)
set_tests_properties(pipeline.cracks_post PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
