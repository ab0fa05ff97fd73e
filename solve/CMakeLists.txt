# crater-solve. Each subfolder with a CMakeLists.txt (cese/, interfaces/, kinematics/,
# materials/, ...) builds a library of its own, so that a broken piece in one folder does not
# stop work on another; a library links the parts its code calls. The top-level .cpp files
# form two libraries:
#   crater_models  the table of modes (modes.cpp) and what it lists for every stage: the
#                  fields a mode registers in the checkpoint, its initial state and its
#                  stepper (hydro_model, hydro_step, kinematic_step, scheme_setup);
#   crater_solver  the time loop (driver): crater-solve only.
# The verification drivers (crater-verify, ...) are built in verify/ at the top level.
file(GLOB SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SUBDIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_library(crater_models STATIC modes.cpp hydro_model.cpp hydro_step.cpp scheme_setup.cpp kinematic_step.cpp)
target_link_libraries(crater_models PUBLIC crater_core crater_cese crater_materials
                      crater_multimaterial crater_interfaces crater_kinematics)
add_library(crater_solver STATIC driver.cpp)
target_link_libraries(crater_solver PUBLIC crater_models)
add_executable(crater-solve main.cpp)
target_link_libraries(crater-solve PRIVATE crater_solver)
