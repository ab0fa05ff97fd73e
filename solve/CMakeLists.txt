# crater-solve. Each subfolder with a CMakeLists.txt (cese/, interfaces/, kinematics/,
# materials/, ...) builds a library of its own, so that a broken piece in one folder does not
# stop work on another; a library links the parts its code calls. The top-level .cpp files
# form two libraries:
#   crater_models  what a mode's state is, for every stage: the fields it registers in the
#                  checkpoint and its initial state (hydro_model, scheme_setup; the kinematic
#                  mode's prescribed velocity is sampled by its stepper, kinematic_step);
#   crater_solver  the time loop and the steppers (driver, hydro_step): crater-solve only.
# The verification drivers (crater-verify, ...) are built in verify/ at the top level.
file(GLOB SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SUBDIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_library(crater_models STATIC hydro_model.cpp scheme_setup.cpp kinematic_step.cpp)
target_link_libraries(crater_models PUBLIC crater_core crater_cese crater_materials
                      crater_multimaterial crater_interfaces crater_kinematics)
add_library(crater_solver STATIC driver.cpp hydro_step.cpp)
target_link_libraries(crater_solver PUBLIC crater_models)
add_executable(crater-solve main.cpp)
target_link_libraries(crater-solve PRIVATE crater_solver)
