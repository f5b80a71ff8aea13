# Fails when one of the given executables (EXES, ';'-separated) loads libGL, libOpenGL or libGLX
# at link time. The render code calls GL only through its loaded table; linking the GLVND
# libraries next to OSMesa makes their stubs shadow OSMesa's entry points (graphics-stack
# note, pitfall 2). The windowed workbench gets its GL from GLFW at run time.
foreach(exe IN LISTS EXES)
  execute_process(COMMAND ldd "${exe}" OUTPUT_VARIABLE deps RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd failed on ${exe}")
  endif()
  foreach(bad libGL.so libOpenGL.so libGLX.so libGLX_)
    string(FIND "${deps}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${exe} links ${bad}:\n${deps}")
    endif()
  endforeach()
  message(STATUS "${exe}: no libGL/libOpenGL/libGLX")
endforeach()
