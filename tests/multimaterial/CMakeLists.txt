# Multimaterial mode (solve/multimaterial) through the stages, coarse levels of the
# pipelines (seconds each): impact-1d plateaus and separation against the exact impedance
# match, a block translating through void, the coarse Taylor cylinder, a body on a side wall,
# friction against none in a sliding contact, restart bit for bit, the materials' budgets
# labelled with the right bodies (names out of alphabetical order).
set(MM_SCENES ${PROJECT_SOURCE_DIR}/pipelines/multimaterial)
set(MM_OUT ${CMAKE_CURRENT_BINARY_DIR})
# multimaterial.NAME runs SCRIPT.sh BIN SCENES OUT PYTHON HELPERS (HELPERS: the folder of
# check.py, or for restart.sh that of the pipeline tests' comparison script).
function(mm_test name script helpers)
  add_test(NAME multimaterial.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh ${CRATER_BIN} ${MM_SCENES} ${MM_OUT}/${script}
                   ${SYSTEM_PYTHON} ${helpers})
  set_tests_properties(multimaterial.${name} PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
endfunction()
mm_test(impact_1d impact_1d ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(block_translate block ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(taylor_coarse taylor ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(side_wall side_wall ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(friction friction ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(correction correction ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(outflow outflow ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(wall_impulse walls ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(restart_bit_for_bit restart ${PROJECT_SOURCE_DIR}/tests/pipeline)
# The ParaView files of taylor_coarse's run, read back by VTK: the per-material physical
# arrays, NaN outside the body, plausible von Mises, the CE/SE unknowns only with --raw.
add_test(NAME multimaterial.taylor_paraview
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vti.py --bin ${CRATER_BIN}
                 --scene ${MM_SCENES}/taylor.toml --materials ${PROJECT_SOURCE_DIR}/data/materials.toml
                 --run ${MM_OUT}/taylor/run --post ${MM_OUT}/taylor/taylor --work ${MM_OUT}/taylor_paraview)
set_tests_properties(multimaterial.taylor_coarse PROPERTIES FIXTURES_SETUP mm_taylor_run)
set_tests_properties(multimaterial.taylor_paraview PROPERTIES FIXTURES_REQUIRED mm_taylor_run
                     ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
mm_test(material_labels labels ${CMAKE_CURRENT_SOURCE_DIR})
# make impact-map's script on two cells of the map (0.1 and 6 km/s, CFL 0.5, 0.8 mm, 1 us).
add_test(NAME multimaterial.impact_map_smoke
         COMMAND bash -c "rm -rf '${MM_OUT}/impact_map' && ${SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/pipelines/impact-map/map.py --bin ${CRATER_BIN} --out ${MM_OUT}/impact_map --speeds 0.1 6 --cfls 0.5 --pairs al --cell-size 0.8 --end-time 1 --jobs 2 && ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_impact_map.py ${MM_OUT}/impact_map")
set_tests_properties(multimaterial.impact_map_smoke PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1"
                     TIMEOUT 120)
# Restart bit for bit with cracks present (the coarse spall-1d level with crack growth).
add_test(NAME multimaterial.restart_cracks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart_cracks.sh ${CRATER_BIN} ${PROJECT_SOURCE_DIR}/pipelines/spall-1d
                 ${MM_OUT}/restart_cracks ${SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/pipeline)
set_tests_properties(multimaterial.restart_cracks PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
# make crack-2d's coarse level (a spall crack under a short flyer that must bend, about
# 30 s on one thread): a crack, its centreline not straight, the mass error bounded.
mm_test(spall_coarse spall_coarse ${CMAKE_CURRENT_SOURCE_DIR})
# A 3 mm plate: perforated, the hole measured, no crater floor.
mm_test(spall_perforated spall_perforated ${CMAKE_CURRENT_SOURCE_DIR})
mm_test(crack_2d crack_2d ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(multimaterial.crack_2d PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1" TIMEOUT 120)
# Its 20 cells per mm level to 2.5 us (about 25 s on one core): past the non-physical state
# at 1.96 us that a fragment filled as void caused (crack_2d_fine.sh).
mm_test(crack_2d_fine crack_2d_fine ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(multimaterial.crack_2d_fine PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1" TIMEOUT 180)
# make plugging's coarse level (0.5 mm, 298 m/s, 200 us; about 50 s on one idle core): the plug
# separates, the residual velocity settles within its measured convergence, mass within 0.1 %.
mm_test(plugging_coarse plugging_coarse ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(multimaterial.plugging_coarse PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1" TIMEOUT 300)
