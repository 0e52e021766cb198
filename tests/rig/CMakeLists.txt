set(rig_test_libs inkrig::rig inkrig::io inkrig::test_support)
inkrig_add_test(rig joints COST 40 SOURCES tst_joints.cpp LIBS ${rig_test_libs})
inkrig_add_test(rig skinning COST 50 SOURCES tst_skinning.cpp LIBS ${rig_test_libs})
inkrig_add_test(rig quality SOURCES tst_quality.cpp LIBS ${rig_test_libs})
inkrig_add_test(rig skin_kernels SOURCES tst_skin_kernels.cpp LIBS inkrig::rig)
if(TARGET inkrig_rig_skin_kernels)
  add_test(NAME rig::skin_kernels_share_no_code COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
    "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:inkrig_rig_skin_kernels>,|>"
    -P ${PROJECT_SOURCE_DIR}/cmake/CheckKernelObjects.cmake)
  set_tests_properties(rig::skin_kernels_share_no_code PROPERTIES LABELS rig)
endif()
