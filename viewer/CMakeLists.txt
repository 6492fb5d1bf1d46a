# The desktop debugger (docs/viewer.md). Two parts:
#   hyposcope_viewer_logic  GL-free: selection, navigation, breakpoints, playback, markers, the event
#                           list, the map view's camera and picking, scripts. Unit-tested.
#   hyposcope-viewer        Dear ImGui + GLFW windows that draw it (app/), one file per window.
file(GLOB HYPOSCOPE_VIEWER_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/logic/*.cpp)
add_library(hyposcope_viewer_logic STATIC ${HYPOSCOPE_VIEWER_LOGIC_SOURCES})
target_include_directories(hyposcope_viewer_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(hyposcope_viewer_logic PUBLIC hyposcope_core Eigen3::Eigen)

# Dear ImGui 1.86 from Debian's libimgui-dev: libimgui.a already holds the GLFW and OpenGL 3
# backends (imgui_impl_glfw.cpp, imgui_impl_opengl3.cpp built from the package's backend sources).
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
find_package(OpenGL COMPONENTS OpenGL)
if(IMGUI_FOUND AND GLFW_FOUND AND TARGET OpenGL::OpenGL)
  file(GLOB HYPOSCOPE_VIEWER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
  list(REMOVE_ITEM HYPOSCOPE_VIEWER_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_library(hyposcope_viewer_app STATIC ${HYPOSCOPE_VIEWER_APP_SOURCES})
  target_include_directories(hyposcope_viewer_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app /usr/include/imgui/backends)
  target_link_libraries(hyposcope_viewer_app PUBLIC hyposcope_viewer_logic hyposcope_render PkgConfig::IMGUI
                        PkgConfig::GLFW OpenGL::OpenGL ${CMAKE_DL_LIBS} Threads::Threads)
  add_executable(hyposcope-viewer ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  target_link_libraries(hyposcope-viewer PRIVATE hyposcope_viewer_app)
  set_target_properties(hyposcope-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  message(WARNING "hyposcope-viewer not built: needs libimgui-dev, libglfw3-dev and OpenGL (make deps)")
endif()
