# The clouds module: simulation, lighting and rendering of dynamic clouds.
# It depends on the engine's public headers only.
add_library(clouds INTERFACE)
target_link_libraries(clouds INTERFACE engine)
