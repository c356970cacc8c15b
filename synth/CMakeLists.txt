# Synthetic corpus: random analytic mechanical parts built with OpenCASCADE.
add_library(nvd_synth STATIC
  random.cpp seed_split.cpp part_check.cpp solid_builder.cpp edge_selection.cpp profiles.cpp
  holes.cpp cut_tools.cpp bosses.cpp fillets.cpp
  plate.cpp bracket.cpp flange.cpp shaft.cpp housing.cpp
  generate_part.cpp part_export.cpp)
target_include_directories(nvd_synth SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(nvd_synth PUBLIC nvd_options nvd_core
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
  TKFillet TKShHealing TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209)
