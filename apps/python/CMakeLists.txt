# The Python module `vmbeam` (pybind11): built when pybind11 and a Python with NumPy are found,
# into build/python/vmbeam, which tests/python puts on PYTHONPATH.
set(_vmbeam_python_module_dir ${PROJECT_BINARY_DIR}/python/vmbeam)
pybind11_add_module(_vmbeam vmbeam_module.cpp)
target_link_libraries(_vmbeam PRIVATE vmbeam_app)
set_target_properties(_vmbeam PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_vmbeam_python_module_dir})
configure_file(vmbeam/__init__.py ${_vmbeam_python_module_dir}/__init__.py COPYONLY)
