add_subdirectory(shellmap)
