add_subdirectory(support)
add_subdirectory(geometry)
add_subdirectory(io)
