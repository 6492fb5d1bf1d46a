file(GLOB HYPOSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hyposcope ${HYPOSCOPE_CLI_SOURCES})
# hyposcope_render brings EGL/OpenGL for `render` PNG output; without a device it reports so and SVG still works.
target_link_libraries(hyposcope PRIVATE hyposcope_core hyposcope_render)
set_target_properties(hyposcope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
