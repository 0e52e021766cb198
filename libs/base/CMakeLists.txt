add_library(inkrig_base INTERFACE)
add_library(inkrig::base ALIAS inkrig_base)
target_include_directories(inkrig_base INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(inkrig_base INTERFACE cxx_std_23)
