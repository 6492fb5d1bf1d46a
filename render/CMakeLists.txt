# hyposcope_render: Scene -> pixels with OpenGL 3.3 core, on screen or off screen through EGL.
# GL entry points come straight from GLVND's libOpenGL (OpenGL::OpenGL), which exports every core
# function and dispatches to the vendor of the current context; EGL from libEGL (OpenGL::EGL).
# No GLX, no loader library. It includes no ImGui or HTTP header.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
file(GLOB HYPOSCOPE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hyposcope_render STATIC ${HYPOSCOPE_RENDER_SOURCES})
target_include_directories(hyposcope_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hyposcope_render PUBLIC hyposcope_core PRIVATE OpenGL::OpenGL OpenGL::EGL)
