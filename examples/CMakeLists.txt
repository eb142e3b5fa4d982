# Example programs, built on the runtime alone (like an embedder would use otgen).
add_subdirectory(kroeger)
