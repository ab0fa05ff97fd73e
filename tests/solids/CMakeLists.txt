# Elastic-plastic solids: models, radial return, the solid Physics in the CE/SE scheme and
# the coarse ep-piston level. Fast (seconds); prefix solids.
include(GoogleTest)
file(GLOB SOLIDS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(solids_tests ${SOLIDS_TEST_SOURCES})
target_link_libraries(solids_tests PRIVATE crater_materials crater_cese crater_exact
                      crater_physics GTest::gtest_main)
gtest_discover_tests(solids_tests TEST_PREFIX "solids." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")

# The coarse free-face Wilkins level through pre -> solve and the pipeline's script (a few
# seconds): speeds, plateaus, HEL, release arrival, free-surface velocity.
add_test(NAME solids.wilkins_free_coarse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wilkins_free.sh ${CRATER_BIN}
                 ${PROJECT_SOURCE_DIR}/pipelines/solids/wilkins-free.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/wilkins_free ${SYSTEM_PYTHON}
                 ${PROJECT_SOURCE_DIR}/pipelines/solids ${CMAKE_CURRENT_SOURCE_DIR}/check_wilkins_free.py)
set_tests_properties(solids.wilkins_free_coarse PROPERTIES
                     ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")

# The coarse spall-1d level (plate-impact spall with void growth) and its damage-free run
# through pre -> solve -> post and the pipeline's script (about a minute).
add_test(NAME solids.spall_1d_coarse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spall_1d.sh ${CRATER_BIN} ${PROJECT_SOURCE_DIR}/pipelines/spall-1d
                 ${CMAKE_CURRENT_BINARY_DIR}/spall_1d ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_spall_1d.py)
set_tests_properties(solids.spall_1d_coarse PROPERTIES
                     ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1" TIMEOUT 300)
