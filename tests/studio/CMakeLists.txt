inkrig_add_test(studio ui SOURCES tst_studio.cpp LIBS inkrig_studio inkrig::test_support)

# The rendering test needs an X display.
inkrig_add_test(studio screenshot SOURCES tst_screenshot.cpp LIBS Qt6::Gui XVFB)
target_compile_definitions(tst_studio_screenshot PRIVATE
  INKRIG_STUDIO_PATH="$<TARGET_FILE:inkrig-studio>" INKRIG_CLI_PATH="$<TARGET_FILE:inkrig>")
add_dependencies(tst_studio_screenshot inkrig-studio inkrig)

# The widgets' arithmetic without a widget: the timeline's axis and rows, the posed scene.
inkrig_add_test(studio layout SOURCES tst_studio_layout.cpp LIBS inkrig_studio inkrig::test_support)
