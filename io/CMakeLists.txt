add_library(nvd_io STATIC
  input_file.cpp
  output_file.cpp
  stop_signals.cpp
  atomic_output_folder.cpp
  text_tokens.cpp
  ply_header.cpp
  ply_read.cpp
  ply_write.cpp
  xyz.cpp
  obj.cpp
  stl.cpp
  off.cpp
  readers.cpp
  validate.cpp
  canonical.cpp
  npy.cpp
  grid_npy.cpp
)
target_link_libraries(nvd_io PUBLIC nvd_core nvd_options PRIVATE nlohmann_json::nlohmann_json)
