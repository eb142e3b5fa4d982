# The otgen command line tool, built on runtime + generated only.
file(GLOB OTGEN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER OTGEN_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
find_package(fmt REQUIRED)
# The independent trajectory verifier (docs/method.md section 9), one library for the tests
# and `otgen report`. In a subdirectory, so the glob above does not take it into the CLI.
add_library(otgen_verifier STATIC ${CMAKE_CURRENT_SOURCE_DIR}/verifier/verifier.cpp)
target_include_directories(otgen_verifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_verifier PUBLIC otgen_runtime)
add_library(otgen_cli_lib STATIC ${OTGEN_CLI_SOURCES})
target_include_directories(otgen_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # Debian: nlohmann-json3-dev
target_link_libraries(otgen_cli_lib PUBLIC otgen_runtime otgen_verifier fmt::fmt Threads::Threads)
target_link_libraries(otgen_cli_lib PRIVATE nlohmann_json::nlohmann_json)
add_executable(otgen main.cpp)
add_executable(otgen::cli ALIAS otgen)
target_link_libraries(otgen PRIVATE otgen_cli_lib)
