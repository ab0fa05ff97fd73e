# The in-memory verification drivers: each runs a case of one solver part against its exact
# or reference solution, without checkpoints, and prints or writes its level record for the
# pipelines. One program per <name>_main.cpp (crater-<name>), each linking only the part it
# verifies (which brings crater_core with it).
function(crater_verify_driver name)
  string(REPLACE "-" "_" stem ${name})
  add_executable(crater-${name} ${stem}_main.cpp)
  target_link_libraries(crater-${name} PRIVATE ${ARGN})
endfunction()

# crater-verify: the CE/SE scheme on Euler fluids against Riemann, Sedov and Noh solutions.
crater_verify_driver(verify crater_cese crater_physics crater_exact)
# crater-solids-verify: the elastic-plastic solid against the exact piston solution.
crater_verify_driver(solids-verify crater_materials)
# crater-impact-exact: the exact impedance match of a planar impact scene.
crater_verify_driver(impact-exact crater_multimaterial)
# crater-fronts: marker front tracking in prescribed velocity fields.
crater_verify_driver(fronts crater_interfaces)
