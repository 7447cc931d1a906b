build_opencl = false
