# OBJ reader (C99, used by the CLI and the tests) and the ccsmooth tool.
obj_reader_lib = static_library('ccs_obj_reader', 'obj_reader.c',
  include_directories: inc)
build_cli = false
