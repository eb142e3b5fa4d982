# The embeddable runtime: no GiNaC, no allocation in the solve path.
file(GLOB OTGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(otgen_runtime STATIC ${OTGEN_RUNTIME_SOURCES})
target_include_directories(otgen_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                ${OTGEN_GENERATED_ROOT})
target_compile_options(otgen_runtime PRIVATE -O3)
if(OTGEN_REGENERATE)
  add_dependencies(otgen_runtime otgen_generated)
endif()
