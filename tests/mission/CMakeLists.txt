add_subdirectory(lang)
add_subdirectory(engine)
