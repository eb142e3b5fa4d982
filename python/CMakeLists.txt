# The Python module `otgen` (pybind11), built on the runtime: -DOTGEN_BUILD_PYTHON=ON. The
# interpreter is the one pybind11 and NumPy were installed for (Debian: /usr/bin/python3;
# choose another with -DPython_EXECUTABLE=...).
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(otgen_python MODULE otgen_python.cpp)
set_target_properties(otgen_python PROPERTIES OUTPUT_NAME otgen)
target_link_libraries(otgen_python PRIVATE otgen_runtime)
target_compile_definitions(otgen_python PRIVATE OTGEN_VERSION="${PROJECT_VERSION}")

# The pytest suite and the plotting example, with the module of this build on the path.
set(OTGEN_PYTHON_ENV PYTHONPATH=$<TARGET_FILE_DIR:otgen_python> MPLBACKEND=Agg)
add_test(NAME python.pytest
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests)
add_test(NAME python.plot_example
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/plot_trajectory.py
                 ${CMAKE_CURRENT_BINARY_DIR}/plot_trajectory.png)
set_tests_properties(python.pytest python.plot_example PROPERTIES ENVIRONMENT
                     "${OTGEN_PYTHON_ENV}")

