# The command-line program. Headless: it renders through the off-screen context only and links no
# libGL (graphics-stack note, pitfall 2).
add_executable(ssfsrvm
  main.cpp
  hull_options.cpp
  hull_figure.cpp
  commands.cpp
  report_command.cpp
  render_command.cpp
  section_command.cpp
  analyze_command.cpp
  ikeda_command.cpp
)
target_include_directories(ssfsrvm PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ssfsrvm PRIVATE ssfsrvm_solver ssfsrvm_render_offscreen CLI11::CLI11 ssfsrvm_warnings)
