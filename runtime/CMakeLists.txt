# The embeddable runtime: no GiNaC, no allocation in the solve path.
file(GLOB OTGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(otgen_runtime STATIC ${OTGEN_RUNTIME_SOURCES})
target_include_directories(otgen_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                ${OTGEN_GENERATED_ROOT})
target_compile_options(otgen_runtime PRIVATE -O3)
# Eigen (header-only): the small dense solve of the Step-2 refinement, fixed-size, no heap.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(otgen_runtime PRIVATE Eigen3::Eigen)
if(OTGEN_REGENERATE)
  add_dependencies(otgen_runtime otgen_generated)
endif()
