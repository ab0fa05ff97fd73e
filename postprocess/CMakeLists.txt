file(GLOB POST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp)
list(REMOVE_ITEM POST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(crater_post STATIC ${POST_SOURCES})
# Reading a checkpoint needs the modes' field registration (crater_models: the hydro
# solver's arrays, the material physics for primitives; the multimaterial model for its
# fields) and the front metrics (crater_interfaces); not the time loop.
target_link_libraries(crater_post PUBLIC crater_models crater_multimaterial crater_interfaces)
add_executable(crater-post main.cpp)
target_link_libraries(crater-post PRIVATE crater_post)
