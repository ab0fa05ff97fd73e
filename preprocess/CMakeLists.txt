file(GLOB PRE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PRE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(crater_pre STATIC ${PRE_SOURCES})
target_include_directories(crater_pre PUBLIC ${GMSH_INCLUDE_DIR})
# The modes' initial states (crater_models, the multimaterial model) and gmsh for the
# geometry; not the time loop.
target_link_libraries(crater_pre PUBLIC crater_models crater_multimaterial ${GMSH_LIBRARY})
add_executable(crater-pre main.cpp)
target_link_libraries(crater-pre PRIVATE crater_pre)
