# The derivation: GiNaC states the equations of every case and eliminates them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
add_library(otgen_derive STATIC src/phase_integration.cpp src/solve.cpp src/case_derivation.cpp
                                src/position_step1.cpp src/velocity_step1.cpp src/position_brake.cpp src/position_step2.cpp src/free_step1.cpp
                                src/self_check.cpp)
target_include_directories(otgen_derive PUBLIC include)
target_link_libraries(otgen_derive PUBLIC PkgConfig::GINAC)
add_executable(otgen-derive src/main.cpp)
target_link_libraries(otgen-derive PRIVATE otgen_derive)
