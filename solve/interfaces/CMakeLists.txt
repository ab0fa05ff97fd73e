# crater_interfaces: marker fronts (advection, reseeding, projection to the grid, crack
# loops and their merging). Every .cpp here is part of it (glob).
file(GLOB IF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER IF_SOURCES EXCLUDE REGEX "_main\\.cpp$")
add_library(crater_interfaces STATIC ${IF_SOURCES})
target_link_libraries(crater_interfaces PUBLIC crater_core crater_kinematics)
