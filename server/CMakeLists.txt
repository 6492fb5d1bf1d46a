# hyposcope_server: the HTTP inspection server's handlers, workers and stores, as a library the
# tests run in process; hyposcope-server: the executable `hyposcope serve` runs (cli/cmd_front.cpp).
# cpp-httplib is Debian's libcpp-httplib-dev: a compiled library with its pkg-config flags (it was
# built with OpenSSL, zlib and brotli support, so the header must see the same definitions).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

file(GLOB HYPOSCOPE_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hyposcope_server STATIC ${HYPOSCOPE_SERVER_SOURCES})
target_include_directories(hyposcope_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hyposcope_server PUBLIC hyposcope_core PRIVATE hyposcope_render PkgConfig::HTTPLIB Threads::Threads)
# The web inspector is served from the source tree: it has no build step.
target_compile_definitions(hyposcope_server PRIVATE HYPOSCOPE_WEB_DIR="${CMAKE_SOURCE_DIR}/web")

add_executable(hyposcope-server ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(hyposcope-server PRIVATE hyposcope_server)
set_target_properties(hyposcope-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
