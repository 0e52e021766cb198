inkrig_add_library(rig SOURCES
  src/attach_pieces.cpp
  src/build_rig.cpp
  src/build_skeleton.cpp
  src/build_spine_tree.cpp
  src/compute_weights.cpp
  src/find_joints.cpp
  src/heat_weights.cpp
  src/joint_edits.cpp
  src/make_demo_motion.cpp
  src/measure_body_field.cpp
  src/pose.cpp
  src/skin_mesh.cpp
  src/symmetrise_joints.cpp)
target_link_libraries(inkrig_rig PUBLIC inkrig::geometry)

# The vector skinning kernels (src/skin_kernels.h), each file compiled for its instruction set;
# skin_mesh.cpp checks the processor before it calls one. Their objects share no code with the
# rest (rig::skin_kernels_share_no_code).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(avx512 src/skin_avx512_linear.cpp src/skin_avx512_dual_quaternion.cpp)
  add_library(inkrig_rig_skin_kernels OBJECT src/skin_avx2.cpp ${avx512})
  set_source_files_properties(src/skin_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  # (GCC 12's own avx512fintrin.h trips -Wmaybe-uninitialized in some intrinsics.)
  set_source_files_properties(${avx512} PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx2;-mfma;-mbmi;-mbmi2;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
  target_compile_definitions(inkrig_rig_skin_kernels PRIVATE INKRIG_SKIN_SIMD)
  inkrig_set_warnings(inkrig_rig_skin_kernels)
  target_sources(inkrig_rig PRIVATE $<TARGET_OBJECTS:inkrig_rig_skin_kernels>)
  target_compile_definitions(inkrig_rig PRIVATE INKRIG_SKIN_SIMD)
endif()
