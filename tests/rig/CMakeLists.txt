set(rig_test_libs inkrig::rig inkrig::io inkrig::test_support)
inkrig_add_test(rig joints SOURCES tst_joints.cpp LIBS ${rig_test_libs})
inkrig_add_test(rig skinning SOURCES tst_skinning.cpp LIBS ${rig_test_libs})
inkrig_add_test(rig quality SOURCES tst_quality.cpp LIBS ${rig_test_libs})
