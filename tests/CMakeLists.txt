add_subdirectory(base)
add_subdirectory(engine)
add_subdirectory(rl)
add_subdirectory(app)
