# The embeddable runtime: no GiNaC, no allocation in the solve path.
file(GLOB OTGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(otgen_runtime STATIC ${OTGEN_RUNTIME_SOURCES})
add_library(otgen::runtime ALIAS otgen_runtime)
# PIC: a shared object (the Python module, an embedder's plugin) can link it.
set_target_properties(otgen_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_compile_features(otgen_runtime PUBLIC cxx_std_20)
# The public headers do not include the generated solvers: these are compiled in.
target_include_directories(otgen_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${OTGEN_GENERATED_ROOT})
# -O3 on the solver whatever the build type but Debug (the parent's flags stay the parent's).
target_compile_options(otgen_runtime PRIVATE
  $<$<AND:$<NOT:$<CONFIG:Debug>>,$<CXX_COMPILER_ID:GNU,Clang,AppleClang>>:-O3>)
# Eigen (header-only): the small dense solve of the Step-2 refinement, fixed-size, no heap.
# Build-only, so that neither the package nor its users need Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(otgen_runtime PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
if(OTGEN_REGENERATE)
  add_dependencies(otgen_runtime otgen_generated)
endif()
