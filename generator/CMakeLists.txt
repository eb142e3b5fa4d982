# The generator: derived expressions -> straight-line IR -> C++ solvers and op counts.
add_library(otgen_generator STATIC src/program.cpp src/from_ginac.cpp src/cpp_printer.cpp
                                   src/emit.cpp)
target_include_directories(otgen_generator PUBLIC include)
target_link_libraries(otgen_generator PUBLIC otgen_derive)
add_executable(otgen-generate src/main.cpp)
target_link_libraries(otgen-generate PRIVATE otgen_generator)

# Regenerate into the build tree on every build where derive/ or generator/ changed.
set(OTGEN_FRESH_DIR ${PROJECT_BINARY_DIR}/generated_root)
add_custom_command(
  OUTPUT ${OTGEN_FRESH_DIR}/generated/op_counts.json
  COMMAND otgen-generate ${OTGEN_FRESH_DIR}
  DEPENDS otgen-generate
  COMMENT "Deriving and generating the solvers"
  VERBATIM)
add_custom_target(otgen_generated ALL DEPENDS ${OTGEN_FRESH_DIR}/generated/op_counts.json)

# `cmake --build build --target regenerate` updates the checked-in generated/.
add_custom_target(regenerate
  COMMAND otgen-generate ${PROJECT_SOURCE_DIR}
  DEPENDS otgen-generate
  COMMENT "Regenerating ${PROJECT_SOURCE_DIR}/generated"
  VERBATIM)
