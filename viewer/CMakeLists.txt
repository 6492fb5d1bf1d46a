# viewer/: the renderer library (render/) now; the desktop debugger (app/) joins it later.
add_subdirectory(render)
