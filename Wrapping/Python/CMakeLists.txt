# The Python package `dig` for VTK's Python (vtkmodules): the module DIG::Filters wrapped by
# vtk_module_wrap_python as dig.DIGFilters, and dig/__init__.py, which imports its classes.
#   PYTHONPATH=<build or prefix>/${DIG_PYTHON_DESTINATION} python3 -c "from dig import vtkNaiveVoxelize"
vtk_module_python_default_destination(DIG_PYTHON_DESTINATION)
set(DIG_PYTHON_DESTINATION "${DIG_PYTHON_DESTINATION}" PARENT_SCOPE)

# Only options VTK 9.1 knows. No TARGET: in a shared build its target is an empty interface and
# VTK 9.2 installs a loader header <TARGET>.h into include/ (with TARGET Python: include/Python.h).
# CMAKE_DESTINATION: the wrapping installs its module properties (required with ParaView's VTK
# too). LIBRARY_DESTINATION: the installed Python module finds libDIGFilters.so relative to itself.
vtk_module_wrap_python(
  MODULES DIG::Filters
  PYTHON_PACKAGE dig
  MODULE_DESTINATION "${DIG_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${DIG_MODULE_LIBDIR}"
  CMAKE_DESTINATION "${DIG_INSTALL_CMAKEDIR}"
  BUILD_STATIC OFF)

# The package's __init__.py, next to the wrapped module in the build tree and in the install.
configure_file(dig/__init__.py
  "${CMAKE_BINARY_DIR}/${DIG_PYTHON_DESTINATION}/dig/__init__.py" COPYONLY)
install(FILES dig/__init__.py DESTINATION "${DIG_PYTHON_DESTINATION}/dig" COMPONENT python)
